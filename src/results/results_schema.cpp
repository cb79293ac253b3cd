#include "results/results_schema.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>

#include "results/results_views.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

// Version 1: runs and the files they read; drive-cycle results and traces; co-simulation
// episodes, their per-step vehicle and ego traces, and collisions.
constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE runs (
  run_id         INTEGER PRIMARY KEY,
  kind           TEXT NOT NULL,   -- 'cycle' or 'run'
  run_key        TEXT,            -- 'run': the resolved configuration without episodes and out;
                                  -- a rerun with the same key continues this run
  command_line   TEXT NOT NULL,
  config_text    TEXT NOT NULL,   -- the resolved configuration (for 'cycle': the vehicle YAML)
  ecosim_version TEXT NOT NULL,
  git_revision   TEXT NOT NULL,
  sumo_version   TEXT,            -- NULL for runs without SUMO
  seed           INTEGER,         -- NULL for runs without randomness
  started_at     TEXT NOT NULL,   -- ISO 8601 UTC
  finished_at    TEXT             -- NULL while the run is in progress or was interrupted
);
CREATE INDEX runs_by_key ON runs (kind, run_key);
CREATE TABLE run_files (
  run_id  INTEGER NOT NULL REFERENCES runs(run_id) ON DELETE CASCADE,
  role    TEXT NOT NULL,          -- 'vehicle', 'map:motor.efficiency_map', 'cycle', ...
  path    TEXT NOT NULL,
  content TEXT NOT NULL,
  PRIMARY KEY (run_id, role)
) WITHOUT ROWID;
CREATE TABLE cycle_results (
  run_id          INTEGER PRIMARY KEY REFERENCES runs(run_id) ON DELETE CASCADE,
  cycle           TEXT NOT NULL,
  vehicle         TEXT NOT NULL,
  duration_s      REAL NOT NULL,
  distance_m      REAL NOT NULL,
  energy_j        REAL NOT NULL,
  wh_per_km       REAL,           -- NULL when the distance is 0
  mpge            REAL,           -- NULL when E_batt <= 0
  soc_start_pct   REAL NOT NULL,
  soc_end_pct     REAL NOT NULL,
  diag_steps                   INTEGER NOT NULL,
  diag_motor_torque_saturated  INTEGER NOT NULL,
  diag_brake_torque_saturated  INTEGER NOT NULL,
  diag_regen_torque_limited    INTEGER NOT NULL,
  diag_off_map_motor_envelope  INTEGER NOT NULL,
  diag_off_map_efficiency      INTEGER NOT NULL,
  diag_off_map_regen_fraction  INTEGER NOT NULL,
  diag_off_map_ocv             INTEGER NOT NULL
);
CREATE TABLE powertrain_steps (
  run_id  INTEGER NOT NULL REFERENCES runs(run_id) ON DELETE CASCADE,
  step    INTEGER NOT NULL,       -- 0-based; goes from sample step to sample step + 1
  time_s  REAL NOT NULL,          -- time at the end of the step
  speed_start_mps REAL NOT NULL,
  speed_end_mps   REAL NOT NULL,
  mg_speed_radps  REAL NOT NULL,
  wheel_torque_nm REAL NOT NULL,
  mg_torque_nm    REAL NOT NULL,
  friction_brake_torque_nm REAL NOT NULL,
  mg_power_w      REAL NOT NULL,
  battery_current_a REAL NOT NULL,
  battery_power_w REAL NOT NULL,
  soc_pct         REAL NOT NULL,
  energy_j        REAL NOT NULL,
  distance_m      REAL NOT NULL,
  PRIMARY KEY (run_id, step)
) WITHOUT ROWID;
CREATE TABLE episodes (
  run_id     INTEGER NOT NULL REFERENCES runs(run_id) ON DELETE CASCADE,
  episode    INTEGER NOT NULL,    -- k: all its randomness comes from (run seed, k)
  run_seed   INTEGER NOT NULL,
  policy     TEXT NOT NULL,       -- the ego's policy
  traffic    TEXT NOT NULL,       -- mix and level policies, e.g. 'mix 0.15/0.55/0.3; level0/level0/level0'
  cars       INTEGER NOT NULL,    -- n_c
  cars_level0 INTEGER NOT NULL, cars_level1 INTEGER NOT NULL, cars_level2 INTEGER NOT NULL,
  steps      INTEGER NOT NULL,    -- decisions taken (fewer after an ego collision)
  soc_start_pct REAL NOT NULL, soc_end_pct REAL NOT NULL,
  distance_m REAL NOT NULL, energy_j REAL NOT NULL,
  mpge       REAL,                -- NULL when E_batt <= 0
  mean_speed_mps REAL NOT NULL,
  ego_lane_changes INTEGER NOT NULL, lane_changes_total INTEGER NOT NULL,
  collision_step INTEGER, collision_time_s REAL, collision_kind TEXT,  -- the ego's, NULL if none
  collisions INTEGER NOT NULL,           -- all vehicles, by ecosim's geometric rule
  sumo_only_collisions INTEGER NOT NULL, -- reported by SUMO but not by the geometric rule
  diag_steps INTEGER NOT NULL, diag_motor_torque_saturated INTEGER NOT NULL,
  diag_brake_torque_saturated INTEGER NOT NULL, diag_regen_torque_limited INTEGER NOT NULL,
  diag_off_map_motor_envelope INTEGER NOT NULL, diag_off_map_efficiency INTEGER NOT NULL,
  diag_off_map_regen_fraction INTEGER NOT NULL, diag_off_map_ocv INTEGER NOT NULL,
  reward_c REAL NOT NULL, reward_v REAL NOT NULL, reward_h REAL NOT NULL, reward_u REAL NOT NULL,
  reward_e REAL NOT NULL, reward_r1 REAL NOT NULL, reward_r2 REAL NOT NULL, reward_r REAL NOT NULL,
  steps_recorded INTEGER NOT NULL,       -- 1 if vehicle_steps and ego_steps hold this episode
  fsm_steps_a INTEGER, fsm_steps_c INTEGER, fsm_steps_l INTEGER,  -- FSM ego: steps per mode;
  fsm_steps_r INTEGER, fsm_steps_p INTEGER,                        -- NULL for other egos
  PRIMARY KEY (run_id, episode)
) WITHOUT ROWID;
CREATE TABLE vehicle_steps (
  run_id  INTEGER NOT NULL, episode INTEGER NOT NULL,
  step    INTEGER NOT NULL,       -- 0 = start, k = after the k-th decision (time k s)
  vehicle INTEGER NOT NULL,       -- 0 = ego ('ego' in SUMO), i = car i - 1 ('car<i-1>')
  level   INTEGER NOT NULL,       -- -1 ego, else 0, 1, 2
  x REAL NOT NULL, y REAL NOT NULL, angle REAL NOT NULL,  -- SUMO position (m) and angle (deg)
  edge TEXT NOT NULL, lane INTEGER NOT NULL,
  ring_pos_m REAL NOT NULL, speed_mps REAL NOT NULL,
  action  INTEGER,                -- 0..6 (maintain .. move right) that led here; NULL at step 0
  PRIMARY KEY (run_id, episode, step, vehicle),
  FOREIGN KEY (run_id, episode) REFERENCES episodes(run_id, episode) ON DELETE CASCADE
) WITHOUT ROWID;
CREATE TABLE ego_steps (
  run_id INTEGER NOT NULL, episode INTEGER NOT NULL, step INTEGER NOT NULL,  -- 1..steps
  action INTEGER NOT NULL, speed_mps REAL NOT NULL,
  mg_speed_radps REAL NOT NULL, wheel_torque_nm REAL NOT NULL, mg_torque_nm REAL NOT NULL,
  friction_brake_torque_nm REAL NOT NULL, mg_power_w REAL NOT NULL,
  battery_current_a REAL NOT NULL, battery_power_w REAL NOT NULL,
  soc_pct REAL NOT NULL, energy_j REAL NOT NULL, distance_m REAL NOT NULL,
  reward_c REAL NOT NULL, reward_v REAL NOT NULL, reward_h REAL NOT NULL, reward_u REAL NOT NULL,
  reward_e REAL NOT NULL, reward_r1 REAL NOT NULL, reward_r2 REAL NOT NULL, reward_r REAL NOT NULL,
  PRIMARY KEY (run_id, episode, step),
  FOREIGN KEY (run_id, episode) REFERENCES episodes(run_id, episode) ON DELETE CASCADE
) WITHOUT ROWID;
CREATE TABLE collisions (
  run_id INTEGER NOT NULL, episode INTEGER NOT NULL, step INTEGER NOT NULL,
  time_s REAL NOT NULL,
  vehicle_a INTEGER NOT NULL, vehicle_b INTEGER NOT NULL,  -- a < b; 0 is the ego
  kind TEXT NOT NULL,             -- rear_end, merge, lane_swap, pass_through
  lane INTEGER NOT NULL,
  sumo_reported INTEGER NOT NULL, -- 1 if SUMO reported the pair in the same step
  PRIMARY KEY (run_id, episode, step, vehicle_a, vehicle_b),
  FOREIGN KEY (run_id, episode) REFERENCES episodes(run_id, episode) ON DELETE CASCADE
) WITHOUT ROWID;
CREATE TABLE training_blocks (
  run_id  INTEGER NOT NULL REFERENCES runs(run_id) ON DELETE CASCADE,
  block   INTEGER NOT NULL,            -- 0, 1, ...: episodes [block * n, (block + 1) * n)
  episodes_end INTEGER NOT NULL,       -- episodes done at the end of the block
  steps_total  INTEGER NOT NULL,       -- learner steps t at the end of the block
  block_steps  INTEGER NOT NULL,
  mean_reward  REAL NOT NULL,          -- mean R per step within the block
  average_reward REAL NOT NULL,        -- the learner's Rbar (mean of all rewards so far)
  collision_rate REAL NOT NULL,        -- share of the block's episodes with an ego collision
  mean_lane_changes REAL NOT NULL,     -- ego lane changes per episode
  mean_speed_mps REAL NOT NULL,
  entropy REAL NOT NULL,               -- mean entropy of pi(o, .) (nats) over observations seen
  states_visited INTEGER NOT NULL,     -- observations seen so far
  PRIMARY KEY (run_id, block)
) WITHOUT ROWID;
)sql";

// Version 2: learning curves that say what the ego meets (entropy weighted by visits, the share of
// visits in kept states); per ego step, the observation it chose on, whether its policy had a row
// there ("kept") or fell back to level-0 ("fallback"), and the probability of the action taken.
// NULL in rows written before version 2 and where a driver has no such thing (the FSM).
constexpr const char* kSchemaV2 = R"sql(
ALTER TABLE training_blocks ADD COLUMN visit_entropy REAL;
ALTER TABLE training_blocks ADD COLUMN kept_visit_share REAL;
ALTER TABLE ego_steps ADD COLUMN observation INTEGER;
ALTER TABLE ego_steps ADD COLUMN policy_source TEXT;
ALTER TABLE ego_steps ADD COLUMN action_probability REAL;
)sql";

// Version 3: every ego collision says which of the paper's two problem scenarios it is
// ("outer_lanes_into_middle", "overtake_cut" or "none"; src/driving/problem_scenarios.hpp), for
// the "w/ filter" rates. NULL for collisions between two other cars and in rows written before.
constexpr const char* kSchemaV3 = R"sql(
ALTER TABLE collisions ADD COLUMN problem_scenario TEXT;
)sql";

// Version 4: evaluation campaigns (`ecosim eval`). A campaign's cells are runs (kind 'eval');
// campaign_cells says which (policy, environment, n_c) each run is; the views over them
// (results_views.cpp) compute the metrics from the stored episodes, so that they are always up to
// date, also for a campaign that is still running.
constexpr const char* kSchemaV4 = R"sql(
CREATE TABLE campaigns (
  campaign_id  INTEGER PRIMARY KEY,
  name         TEXT NOT NULL,
  campaign_key TEXT NOT NULL UNIQUE,  -- what it runs, without episodes per cell, checks and out
  file         TEXT NOT NULL,
  file_text    TEXT NOT NULL,         -- the campaign file as last run
  command_line TEXT NOT NULL,         -- the last command that ran it
  episodes_per_cell INTEGER NOT NULL, -- as last asked
  started_at   TEXT NOT NULL,
  finished_at  TEXT                   -- NULL while a cell has episodes missing
);
CREATE TABLE campaign_cells (
  campaign_id INTEGER NOT NULL REFERENCES campaigns(campaign_id) ON DELETE CASCADE,
  position    INTEGER NOT NULL,       -- order in the campaign file
  policy      TEXT NOT NULL,          -- the campaign's names
  environment TEXT NOT NULL,
  cars        INTEGER NOT NULL,       -- n_c
  run_id      INTEGER NOT NULL REFERENCES runs(run_id),
  episodes    INTEGER NOT NULL,       -- asked for
  PRIMARY KEY (campaign_id, policy, environment, cars)
) WITHOUT ROWID;
)sql";

// Version 5 (issue 18): episodes.kinetic_energy_change_j, 1/2 M (v_end^2 - v_start^2) of the ego
// (NULL in rows written before), for the energy columns of cell_metrics (results_views.cpp).
constexpr const char* kSchemaV5 = R"sql(
ALTER TABLE episodes ADD COLUMN kinetic_energy_change_j REAL;
)sql";

// Version 6 (issue 20): episodes.ego_addon_aborts, the lane changes the ego's safety add-on gave up
// (0 without the add-on; NULL in rows written before).
constexpr const char* kSchemaV6 = R"sql(
ALTER TABLE episodes ADD COLUMN ego_addon_aborts INTEGER;
)sql";

// Version 7 (issue 23): the fleet's energy. Per episode and group (all: the ego and every car;
// ego; cars: every car but the ego; level0, level1, level2: the cars of a level; the groups of
// cars only where there are any) the vehicles at the
// start, how many of them left after a collision (counted until then), their total distance and
// battery energy, and the MPGe of those totals (NULL when the energy is <= 0). Per car
// (vehicle i = car i - 1, as in vehicle_steps) only when every step is recorded. Episodes stored
// before version 7, or with fleet.energy off, have no rows.
constexpr const char* kSchemaV7 = R"sql(
CREATE TABLE fleet_energy (
  run_id INTEGER NOT NULL, episode INTEGER NOT NULL,
  fleet TEXT NOT NULL,          -- 'all', 'ego', 'cars', 'level0', 'level1', 'level2'
  vehicles INTEGER NOT NULL, removed INTEGER NOT NULL,
  distance_m REAL NOT NULL, energy_j REAL NOT NULL,
  mpge REAL,                    -- of the totals; NULL when energy_j <= 0
  PRIMARY KEY (run_id, episode, fleet),
  FOREIGN KEY (run_id, episode) REFERENCES episodes(run_id, episode) ON DELETE CASCADE
) WITHOUT ROWID;
CREATE TABLE fleet_cars (
  run_id INTEGER NOT NULL, episode INTEGER NOT NULL,
  vehicle INTEGER NOT NULL, level INTEGER NOT NULL,
  distance_m REAL NOT NULL, energy_j REAL NOT NULL,
  removed_step INTEGER,         -- the step of its collision; NULL if it stayed to the end
  PRIMARY KEY (run_id, episode, vehicle),
  FOREIGN KEY (run_id, episode) REFERENCES episodes(run_id, episode) ON DELETE CASCADE
) WITHOUT ROWID;
)sql";

// Version 8 (issue 30): energy that adds up. Per episode, the traction limit's cuts (the steps
// whose commanded speed the vehicle's powertrain could not deliver, and the m/s cut over them: the
// ego's, and every car's summed) and the steps whose battery energy fell short of the wheels' work
// (the energy balance, spec section 8: the ego's, and the cars' where their energy is counted, else
// NULL). Per ego step, the driver's command before the limit (speed_mps is the speed reached) and
// the acceleration reached. NULL in rows written before.
constexpr const char* kSchemaV8 = R"sql(
ALTER TABLE episodes ADD COLUMN limit_cut_steps INTEGER;
ALTER TABLE episodes ADD COLUMN limit_cut_mps REAL;
ALTER TABLE episodes ADD COLUMN cars_limit_cut_steps INTEGER;
ALTER TABLE episodes ADD COLUMN cars_limit_cut_mps REAL;
ALTER TABLE episodes ADD COLUMN balance_violations INTEGER;
ALTER TABLE episodes ADD COLUMN cars_balance_violations INTEGER;
ALTER TABLE ego_steps ADD COLUMN commanded_speed_mps REAL;
ALTER TABLE ego_steps ADD COLUMN accel_mps2 REAL;
)sql";

// Version 9 (issue 32): the anatomy of every ego collision, on its collisions row (NULL for
// collisions between two other cars and in rows written before): who was changing lane in the
// fatal step ('ego', 'other', 'both', 'neither') and, for both, how many steps after the ego's the
// other's change started; for a rear-end whether the ego ran into the car ahead ('struck_ahead')
// or was run into from behind ('struck_from_behind'); the other car's level; the ego's action and
// FSM mode at the fatal step; its last lane change (the step it started, its action and mode
// then); and for the mover's change (the ego's if it moved, else the other car's) the gaps and
// closing speeds to the front and rear cars of its target lane when it started (NULL: no car
// within the observation horizon).
constexpr const char* kSchemaV9 = R"sql(
ALTER TABLE collisions ADD COLUMN mover TEXT;
ALTER TABLE collisions ADD COLUMN change_steps_apart INTEGER;
ALTER TABLE collisions ADD COLUMN rear_end TEXT;
ALTER TABLE collisions ADD COLUMN other_level INTEGER;
ALTER TABLE collisions ADD COLUMN ego_action INTEGER;
ALTER TABLE collisions ADD COLUMN ego_mode TEXT;
ALTER TABLE collisions ADD COLUMN ego_change_step INTEGER;
ALTER TABLE collisions ADD COLUMN ego_change_action INTEGER;
ALTER TABLE collisions ADD COLUMN ego_change_mode TEXT;
ALTER TABLE collisions ADD COLUMN change_of TEXT;
ALTER TABLE collisions ADD COLUMN change_step INTEGER;
ALTER TABLE collisions ADD COLUMN change_front_gap_m REAL;
ALTER TABLE collisions ADD COLUMN change_front_closing_mps REAL;
ALTER TABLE collisions ADD COLUMN change_rear_gap_m REAL;
ALTER TABLE collisions ADD COLUMN change_rear_closing_mps REAL;
)sql";

// Version 10 (issue 32): what the FSM ego evaluated at every recorded step, for tracing its
// collisions against FSM17 (docs/fsm.md): the mode before and after the step's transition, the
// conditions p1-p6 (0 or 1), the front-centre gap they used (NULL: no car within the horizon), the
// adaptive cruise's accelerations towards the front-centre, front-left and front-right cars (NULL
// for a lane that does not exist), and the mode's acceleration before any bound. Rows only for
// recorded episodes with the FSM ego.
constexpr const char* kSchemaV10 = R"sql(
CREATE TABLE fsm_steps (
  run_id INTEGER NOT NULL REFERENCES runs(run_id),
  episode INTEGER NOT NULL,
  step INTEGER NOT NULL,
  mode_before TEXT NOT NULL,
  mode TEXT NOT NULL,
  p1 INTEGER NOT NULL, p2 INTEGER NOT NULL, p3l INTEGER NOT NULL, p3r INTEGER NOT NULL,
  p4l INTEGER NOT NULL, p4c INTEGER NOT NULL, p4r INTEGER NOT NULL, p5 INTEGER NOT NULL,
  p6l INTEGER NOT NULL, p6r INTEGER NOT NULL,
  d_fc_m REAL,
  a_acc_mps2 REAL NOT NULL,
  a_l_mps2 REAL,
  a_r_mps2 REAL,
  a_wanted_mps2 REAL NOT NULL,
  PRIMARY KEY (run_id, episode, step)
);
)sql";

// The script that takes a database of version v to version v + 1 is kMigrations[v].
constexpr const char* kMigrations[] = {kSchemaV1, kSchemaV2, kSchemaV3, kSchemaV4, kSchemaV5,
                                       kSchemaV6, kSchemaV7, kSchemaV8, kSchemaV9, kSchemaV10};
static_assert(std::size(kMigrations) == kResultsSchemaVersion, "one script per version");

int user_version(SqliteDb& db) {
  SqliteStatement s(db, "PRAGMA user_version");
  return s.step() ? static_cast<int>(s.column_int(0)) : 0;
}

using Columns = std::map<std::string, std::set<std::string>>;  // table -> its columns

Columns table_columns(SqliteDb& db) {
  Columns out;
  SqliteStatement q(db,
                    "SELECT m.name, p.name FROM sqlite_master m, pragma_table_info(m.name) p "
                    "WHERE m.type = 'table'");
  while (q.step()) out[q.column_text(0)].insert(q.column_text(1));
  return out;
}

// The tables and columns of the current schema, as the scripts above make them.
const Columns& expected_columns() {
  static const Columns c = [] {
    SqliteDb m = SqliteDb::open_memory("expected-results-schema");
    for (const char* script : kMigrations) m.exec(script);
    return table_columns(m);
  }();
  return c;
}

// A database of the current version that was altered outside ecosim (a table or a column dropped)
// would fail at the first insert, after a run row was written; it is refused before anything is.
void check_columns(SqliteDb& db) {
  const Columns have = table_columns(db);
  for (const auto& [table, columns] : expected_columns()) {
    const auto t = have.find(table);
    for (const std::string& column : columns) {
      if (t == have.end() || !t->second.count(column)) {
        throw InputError(db.path().string() + ": expected results schema " +
                         std::to_string(kResultsSchemaVersion) + "'s " +
                         (t == have.end() ? "table " + table : "column " + table + "." + column) +
                         ", found none (the database was altered outside ecosim); nothing was "
                         "written to it");
      }
    }
  }
}

// Every view as this ecosim defines it. The views hold no data, so a database whose views are
// missing, or were made by another version of ecosim, gets them made anew; a view (or a column of
// one) is not a schema version.
bool views_current(SqliteDb& db) {
  std::map<std::string, std::string> have;
  SqliteStatement q(db, "SELECT name, sql FROM sqlite_master WHERE type = 'view'");
  while (q.step()) have[q.column_text(0)] = q.column_text(1);
  for (const ResultsView& v : results_views()) {
    const auto h = have.find(v.name);
    if (h == have.end() || h->second != v.sql) return false;
  }
  return true;
}

void make_views(SqliteDb& db) {
  const std::vector<ResultsView>& views = results_views();
  for (auto v = views.rbegin(); v != views.rend(); ++v) db.exec("DROP VIEW IF EXISTS " + v->name);
  for (const ResultsView& v : views) db.exec(v.sql);
}

}  // namespace

void ensure_results_schema(SqliteDb& db) {
  SqliteTransaction tx(db);
  const int v = user_version(db);
  if (v > kResultsSchemaVersion) {
    throw Error(db.path().string() + ": results schema version " + std::to_string(v) +
                " is newer than this ecosim understands (" + std::to_string(kResultsSchemaVersion) +
                "); use a newer ecosim");
  }
  for (int from = std::max(v, 0); from < kResultsSchemaVersion; ++from) db.exec(kMigrations[from]);
  // A new database has just been made by the scripts; one that existed may have been altered.
  if (v > 0) check_columns(db);
  if (!views_current(db)) make_views(db);
  db.exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion));
  tx.commit();
}

}  // namespace ecosim
