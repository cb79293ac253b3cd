#pragma once
// The stored episodes as `ecosim episodes` lists them, filtered.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "results/sqlite_db.hpp"

namespace ecosim {

struct EpisodeFilter {
  std::optional<std::int64_t> run;
  bool collisions_only = false;  // episodes that ended in an ego collision
  std::string kind;              // of the ego collision; empty: any
  bool recorded_only = false;    // with per-step rows (replayable)
  int limit = 50;
};

struct EpisodeListRow {
  std::int64_t run_id = 0, episode = 0;
  std::string policy;
  std::int64_t cars = 0, steps = 0;
  std::optional<std::string> collision_kind;
  double collision_time_s = 0;
  std::int64_t ego_lane_changes = 0;
  std::optional<double> mpge;  // NULL when E_batt <= 0
  double mean_speed_mps = 0, soc_start_pct = 0;
  bool recorded = false;
};

struct EpisodeListing {
  std::vector<EpisodeListRow> rows;  // at most filter.limit, by run and episode
  std::int64_t matching = 0;         // all rows that match the filter
};

// Throws InputError if the database has no episodes table.
EpisodeListing list_episodes(SqliteDb& db, const EpisodeFilter& filter);

}  // namespace ecosim
