#include "results/results_schema.hpp"

#include <map>
#include <set>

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
// campaign_cells says which (policy, environment, n_c) each run is; the views over them (kViews)
// compute the metrics from the stored episodes, so that they are always up to date, also for a
// campaign that is still running.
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
// (NULL in rows written before), for the energy columns of cell_metrics (kViews).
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

// The views over the campaigns, made anew after every upgrade (they hold no data, so the current
// definition replaces whatever an older version made): per cell, the paper's four metrics with
// their 95 % intervals (Wilson for the collision rates, normal for the means), and (version 5,
// issue 18) energy beside the mean of per-episode MPGe: the cell's total distance over total energy
// (mpge_total), the episodes whose MPGe is undefined (net regeneration: E_batt <= 0), and the total
// distance over the total energy corrected for the change of kinetic energy,
// E_batt - (KE_end - KE_start) (mpge_ke_corrected; NULL while an episode of the cell has no
// kinetic energy change). gamma = 33.705 kWh/gal * 3.6e6 J/kWh / 1609.344 m/mi, written out as in
// util/mpge.hpp (spec section 5). docs/evaluation.md defines them. Needs SQLite's math functions
// (sqrt), which Debian's libsqlite3 has.
constexpr const char* kViews = R"sql(
DROP VIEW IF EXISTS cell_metrics;
DROP VIEW IF EXISTS cell_sums;
DROP VIEW IF EXISTS cell_episodes;
CREATE VIEW cell_episodes AS
SELECT c.campaign_id, c.position, c.policy, c.environment, c.cars, c.episodes AS planned,
       e.episode, e.collision_step IS NOT NULL AS hit,
       (e.collision_step IS NOT NULL AND NOT EXISTS (
          SELECT 1 FROM collisions k
          WHERE k.run_id = e.run_id AND k.episode = e.episode AND k.vehicle_a = 0
            AND k.problem_scenario IN ('outer_lanes_into_middle', 'overtake_cut'))) AS hit_filtered,
       e.ego_lane_changes AS lane_changes, e.mpge, e.mean_speed_mps AS speed,
       e.distance_m AS distance, e.energy_j AS energy,
       e.energy_j - e.kinetic_energy_change_j AS energy_ke, e.ego_addon_aborts AS aborts,
       e.limit_cut_steps AS cut_steps, e.cars_limit_cut_steps AS cars_cut_steps,
       e.balance_violations + coalesce(e.cars_balance_violations, 0) AS violations
FROM campaign_cells c JOIN episodes e ON e.run_id = c.run_id AND e.episode < c.episodes;
CREATE VIEW cell_sums AS
SELECT c.campaign_id, c.position, c.policy, c.environment, c.cars, c.episodes AS planned,
       count(x.episode) AS n, coalesce(sum(x.hit), 0) AS k, coalesce(sum(x.hit_filtered), 0) AS kf,
       avg(x.lane_changes) AS lc, avg(x.lane_changes * x.lane_changes) AS lc2,
       count(x.mpge) AS nm, avg(x.mpge) AS m, avg(x.mpge * x.mpge) AS m2,
       count(CASE WHEN NOT x.hit THEN x.mpge END) AS nmc,
       avg(CASE WHEN NOT x.hit THEN x.mpge END) AS mc,
       avg(CASE WHEN NOT x.hit THEN x.mpge * x.mpge END) AS mc2,
       avg(x.speed) AS v, avg(x.speed * x.speed) AS v2,
       sum(x.distance) AS dist, sum(x.energy) AS energy, sum(x.energy_ke) AS energy_ke,
       count(x.energy_ke) AS n_ke, sum(x.aborts) AS aborts,
       sum(x.cut_steps) AS cut_steps, sum(x.cars_cut_steps) AS cars_cut_steps,
       sum(x.violations) AS violations
FROM campaign_cells c LEFT JOIN cell_episodes x
  ON x.campaign_id = c.campaign_id AND x.policy = c.policy AND x.environment = c.environment
 AND x.cars = c.cars
GROUP BY c.campaign_id, c.policy, c.environment, c.cars;
CREATE VIEW cell_metrics AS
WITH z AS (SELECT 1.959963984540054 AS z)
SELECT campaign_id, position, policy, environment, cars, planned AS episodes_planned,
       n AS episodes, k AS ego_collisions, kf AS ego_collisions_filtered,
       100.0 * k / n AS collision_rate_pct,
       CASE WHEN k = 0 THEN 0.0 ELSE 100.0 * ((1.0 * k / n + z * z / (2 * n)) - z * sqrt((1.0 * k / n) * (1 - 1.0 * k / n) / n
                + z * z / (4.0 * n * n))) / (1 + z * z / n) END AS collision_rate_lo_pct,
       CASE WHEN k = n THEN 100.0 ELSE 100.0 * ((1.0 * k / n + z * z / (2 * n)) + z * sqrt((1.0 * k / n) * (1 - 1.0 * k / n) / n
                + z * z / (4.0 * n * n))) / (1 + z * z / n) END AS collision_rate_hi_pct,
       100.0 * kf / n AS collision_rate_filtered_pct,
       CASE WHEN kf = 0 THEN 0.0 ELSE 100.0 * ((1.0 * kf / n + z * z / (2 * n)) - z * sqrt((1.0 * kf / n) * (1 - 1.0 * kf / n) / n
                + z * z / (4.0 * n * n))) / (1 + z * z / n) END AS collision_rate_filtered_lo_pct,
       CASE WHEN kf = n THEN 100.0 ELSE 100.0 * ((1.0 * kf / n + z * z / (2 * n)) + z * sqrt((1.0 * kf / n) * (1 - 1.0 * kf / n) / n
                + z * z / (4.0 * n * n))) / (1 + z * z / n) END AS collision_rate_filtered_hi_pct,
       lc AS lane_changes,
       z * sqrt(max(lc2 - lc * lc, 0) / (n - 1)) AS lane_changes_half,
       nm AS mpge_episodes, m AS mpge,
       z * sqrt(max(m2 - m * m, 0) / (nm - 1)) AS mpge_half,
       nmc AS mpge_clean_episodes, mc AS mpge_clean,
       z * sqrt(max(mc2 - mc * mc, 0) / (nmc - 1)) AS mpge_clean_half,
       v AS mean_speed_mps,
       z * sqrt(max(v2 - v * v, 0) / (n - 1)) AS mean_speed_half,
       n - nm AS mpge_undefined_episodes,
       CASE WHEN energy > 0 THEN (33.705 * 3.6e6 / 1609.344) * dist / energy END AS mpge_total,
       CASE WHEN n_ke = n AND energy_ke > 0 THEN (33.705 * 3.6e6 / 1609.344) * dist / energy_ke END AS mpge_ke_corrected,
       aborts AS addon_aborts,
       cut_steps AS limit_cut_steps, cars_cut_steps AS cars_limit_cut_steps,
       violations AS balance_violations
FROM cell_sums, z WHERE n > 0;
)sql";

// The views over the runs (issue 21), made anew like kViews: per run with stored episodes, the
// average reward per step of its ego, sum(R) / sum(T) over the episodes (the objective of
// Algorithm 1 measured on a frozen policy; tools/policy-reward.sh), with the delta-method 95 %
// half-width of that ratio estimator over episodes, var = sum((R_i - r T_i)^2) / (n - 1) /
// (n mean(T)^2) (NULL for a single episode), and the ego collisions with their Wilson 95 % interval
// (as cell_metrics gives a cell's), the mean lane changes and speed per episode. A view of its own,
// so the text of the campaign views stored in existing databases is not touched; no schema version:
// a database without it has incomplete views and gets them on its next write.
constexpr const char* kRunViews = R"sql(
DROP VIEW IF EXISTS run_rewards;
CREATE VIEW run_rewards AS
WITH z AS (SELECT 1.959963984540054 AS z),
r AS (SELECT run_id, min(policy) AS policy, count(*) AS n, sum(steps) AS t,
             sum(reward_r) AS total, sum(collision_step IS NOT NULL) AS k,
             avg(ego_lane_changes) AS lc, avg(mean_speed_mps) AS v
      FROM episodes GROUP BY run_id)
SELECT r.run_id, r.policy, r.n AS episodes, r.t AS steps, r.total AS reward_total,
       r.total / r.t AS reward_per_step,
       CASE WHEN r.n > 1 AND r.t > 0 THEN 1.959963984540054 * sqrt(
         sum((e.reward_r - r.total / r.t * e.steps) * (e.reward_r - r.total / r.t * e.steps))
         / (r.n - 1) / (1.0 * r.t * r.t / r.n)) END AS reward_per_step_half,
       r.k AS ego_collisions, 100.0 * r.k / r.n AS collision_rate_pct,
       CASE WHEN r.k = 0 THEN 0.0 ELSE 100.0 * ((1.0 * r.k / r.n + z * z / (2 * r.n)) - z * sqrt(
         (1.0 * r.k / r.n) * (1 - 1.0 * r.k / r.n) / r.n + z * z / (4.0 * r.n * r.n)))
         / (1 + z * z / r.n) END AS collision_rate_lo_pct,
       CASE WHEN r.k = r.n THEN 100.0 ELSE 100.0 * ((1.0 * r.k / r.n + z * z / (2 * r.n)) + z * sqrt(
         (1.0 * r.k / r.n) * (1 - 1.0 * r.k / r.n) / r.n + z * z / (4.0 * r.n * r.n)))
         / (1 + z * z / r.n) END AS collision_rate_hi_pct,
       r.lc AS lane_changes, r.v AS mean_speed_mps
FROM r JOIN episodes e ON e.run_id = r.run_id, z
GROUP BY r.run_id;
)sql";

// The fleet's energy per campaign cell and group (version 7, issue 23): the episodes with fleet
// rows, their total distance and energy, the MPGe of the totals and its delta-method 95 %
// half-width over episodes, z gamma sqrt(sum((d_i - r e_i)^2) / (n - 1) / n) / mean(e), r the
// ratio of the totals (as run_rewards' reward per step).
constexpr const char* kFleetViews = R"sql(
DROP VIEW IF EXISTS cell_fleet;
CREATE VIEW cell_fleet AS
WITH z AS (SELECT 1.959963984540054 AS z, 33.705 * 3.6e6 / 1609.344 AS g),
f AS (SELECT c.campaign_id, c.position, c.policy, c.environment, c.cars, f.fleet,
             f.distance_m AS d, f.energy_j AS e
      FROM campaign_cells c JOIN fleet_energy f ON f.run_id = c.run_id AND f.episode < c.episodes),
s AS (SELECT campaign_id, min(position) AS position, policy, environment, cars, fleet,
             count(*) AS n, sum(d) AS dist, sum(e) AS energy
      FROM f GROUP BY campaign_id, policy, environment, cars, fleet)
SELECT s.campaign_id, s.position, s.policy, s.environment, s.cars, s.fleet, s.n AS episodes,
       s.dist AS distance_m, s.energy AS energy_j,
       CASE WHEN s.energy > 0 THEN z.g * s.dist / s.energy END AS mpge,
       CASE WHEN s.energy > 0 AND s.n > 1 THEN z.z * z.g * sqrt(
         sum((f.d - s.dist / s.energy * f.e) * (f.d - s.dist / s.energy * f.e)) / (s.n - 1) / s.n)
         / (s.energy / s.n) END AS mpge_half
FROM s JOIN f ON f.campaign_id = s.campaign_id AND f.policy = s.policy
             AND f.environment = s.environment AND f.cars = s.cars AND f.fleet = s.fleet, z
GROUP BY s.campaign_id, s.policy, s.environment, s.cars, s.fleet;
)sql";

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
    for (const char* script : {kSchemaV1, kSchemaV2, kSchemaV3, kSchemaV4, kSchemaV5, kSchemaV6,
                               kSchemaV7, kSchemaV8, kSchemaV9, kSchemaV10}) {
      m.exec(script);
    }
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

bool views_complete(SqliteDb& db) {
  SqliteStatement q(db,
                    "SELECT count(*) FROM sqlite_master WHERE type = 'view' AND name IN "
                    "('cell_episodes', 'cell_sums', 'cell_metrics', 'run_rewards', 'cell_fleet')");
  return q.step() && q.column_int(0) == 5;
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
  if (v < 1) db.exec(kSchemaV1);
  if (v < 2) db.exec(kSchemaV2);
  if (v < 3) db.exec(kSchemaV3);
  if (v < 4) db.exec(kSchemaV4);
  if (v < 5) db.exec(kSchemaV5);
  if (v < 6) db.exec(kSchemaV6);
  if (v < 7) db.exec(kSchemaV7);
  if (v < 8) db.exec(kSchemaV8);
  if (v < 9) db.exec(kSchemaV9);
  if (v < 10) db.exec(kSchemaV10);
  // A new database has just been made by the scripts; one that existed may have been altered.
  if (v > 0) check_columns(db);
  // The views hold no data: made anew after an upgrade, or when one was dropped.
  if (v < kResultsSchemaVersion || !views_complete(db)) {
    db.exec(kViews);
    db.exec(kRunViews);
    db.exec(kFleetViews);
  }
  db.exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion));
  tx.commit();
}

}  // namespace ecosim
