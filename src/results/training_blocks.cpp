#include "results/training_blocks.hpp"

#include "results/insert_statement.hpp"

namespace ecosim {

void write_training_block(SqliteDb& db, std::int64_t run_id, const TrainingBlockRow& b) {
  InsertStatement s(db, "training_blocks",
                    {"run_id", "block", "episodes_end", "steps_total", "block_steps", "mean_reward",
                     "average_reward", "collision_rate", "mean_lane_changes", "mean_speed_mps",
                     "entropy", "visit_entropy", "kept_visit_share", "states_visited"},
                    "INSERT OR REPLACE");
  s.set("run_id", run_id).set("block", b.block).set("episodes_end", b.episodes_end);
  s.set("steps_total", b.steps_total).set("block_steps", b.block_steps);
  s.set("mean_reward", b.mean_reward).set("average_reward", b.average_reward);
  s.set("collision_rate", b.collision_rate).set("mean_lane_changes", b.mean_lane_changes);
  s.set("mean_speed_mps", b.mean_speed_mps).set("entropy", b.entropy);
  s.set("visit_entropy", b.visit_entropy).set("kept_visit_share", b.kept_visit_share);
  s.set("states_visited", b.states_visited);
  s.insert();
}

}  // namespace ecosim
