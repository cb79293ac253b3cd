#include "results/episode_listing.hpp"

#include "util/errors.hpp"

namespace ecosim {

EpisodeListing list_episodes(SqliteDb& db, const EpisodeFilter& f) {
  {
    SqliteStatement has(db, "SELECT count(*) FROM sqlite_master WHERE name = 'episodes'");
    if (!has.step() || has.column_int(0) == 0) {
      throw InputError(db.path().string() +
                       ": no episodes table (not an ecosim results database?)");
    }
  }
  std::string where = "WHERE 1";
  if (f.run) where += " AND e.run_id = ?1";
  if (f.collisions_only) where += " AND e.collision_step IS NOT NULL";
  if (!f.kind.empty()) where += " AND e.collision_kind = ?2";
  if (f.recorded_only) where += " AND e.steps_recorded = 1";
  SqliteStatement q(db,
                    "SELECT e.run_id, e.episode, e.policy, e.cars, e.steps, e.collision_kind, "
                    "e.collision_time_s, e.ego_lane_changes, e.mpge, e.mean_speed_mps, "
                    "e.soc_start_pct, e.steps_recorded, count(*) OVER () "
                    "FROM episodes e " +
                        where + " ORDER BY e.run_id, e.episode LIMIT ?3");
  if (f.run) q.bind(1, *f.run);
  if (!f.kind.empty()) q.bind(2, f.kind);
  q.bind(3, f.limit);
  EpisodeListing out;
  while (q.step()) {
    EpisodeListRow r;
    r.run_id = q.column_int(0);
    r.episode = q.column_int(1);
    r.policy = q.column_text(2);
    r.cars = q.column_int(3);
    r.steps = q.column_int(4);
    if (!q.column_is_null(5)) {
      r.collision_kind = q.column_text(5);
      r.collision_time_s = q.column_double(6);
    }
    r.ego_lane_changes = q.column_int(7);
    if (!q.column_is_null(8)) r.mpge = q.column_double(8);
    r.mean_speed_mps = q.column_double(9);
    r.soc_start_pct = q.column_double(10);
    r.recorded = q.column_int(11) != 0;
    out.matching = q.column_int(12);
    out.rows.push_back(std::move(r));
  }
  return out;
}

}  // namespace ecosim
