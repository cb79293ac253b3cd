#pragma once
// Learning curves: one row of `training_blocks` per block of training episodes.
#include <cstdint>

#include "results/sqlite_db.hpp"

namespace ecosim {

struct TrainingBlockRow {
  int block = 0;         // episodes [block * n, (block + 1) * n)
  int episodes_end = 0;  // episodes done at the end of the block
  std::int64_t steps_total = 0, block_steps = 0;
  double mean_reward = 0;     // per step, within the block
  double average_reward = 0;  // the learner's Rbar
  double collision_rate = 0, mean_lane_changes = 0, mean_speed_mps = 0;  // per episode
  double entropy = 0;           // of pi(o, .), mean over the observations seen
  double visit_entropy = 0;     // the same weighted by visits
  double kept_visit_share = 0;  // visits to observations kept in the policy file (K >= n)
  std::int64_t states_visited = 0;
};

// Inserts or replaces (a resumed training rewrites the block it redoes) the block's row.
void write_training_block(SqliteDb& db, std::int64_t run_id, const TrainingBlockRow& row);

}  // namespace ecosim
