#include "results/run_summary.hpp"

namespace ecosim {

RunSummary read_run_summary(SqliteDb& db, std::int64_t run_id) {
  SqliteStatement q(
      db,
      "SELECT count(*), 100.0 * avg(collision_step IS NOT NULL), avg(ego_lane_changes), "
      "avg(mpge), avg(mean_speed_mps), sum(collisions), sum(sumo_only_collisions), "
      "avg(CASE WHEN collision_step IS NULL THEN mpge END) "
      "FROM episodes WHERE run_id = ?1");
  q.bind(1, run_id);
  RunSummary s;
  if (!q.step()) return s;
  s.episodes = q.column_int(0);
  s.collision_rate_pct = q.column_double(1);
  s.lane_changes = q.column_double(2);
  s.mpge = q.column_double(3);
  s.mean_speed_mps = q.column_double(4);
  s.collisions = q.column_int(5);
  s.sumo_only_collisions = q.column_int(6);
  if (!q.column_is_null(7)) s.mpge_without_collision = q.column_double(7);
  return s;
}

}  // namespace ecosim
