#pragma once
// What `ecosim run` prints at the end: the run's episodes summed up.
#include <cstdint>
#include <optional>

#include "results/sqlite_db.hpp"

namespace ecosim {

struct RunSummary {
  std::int64_t episodes = 0;
  double collision_rate_pct = 0;  // episodes with an ego collision
  double lane_changes = 0;        // ego lane changes per episode
  double mpge = 0;                // mean over episodes
  double mean_speed_mps = 0;
  std::int64_t collisions = 0;            // all vehicles
  std::int64_t sumo_only_collisions = 0;  // pairs only SUMO reported
  // MPGe over the episodes without an ego collision: an episode cut short starts with kinetic
  // energy it never paid for, which inflates its MPGe (docs/training.md). Empty if none.
  std::optional<double> mpge_without_collision;
};

RunSummary read_run_summary(SqliteDb& db, std::int64_t run_id);

}  // namespace ecosim
