#include "results/results_schema.hpp"

#include "util/errors.hpp"

namespace ecosim {
namespace {

// Version 1: runs, the files they read, drive-cycle results and powertrain traces.
constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE runs (
  run_id         INTEGER PRIMARY KEY,
  kind           TEXT NOT NULL,   -- 'cycle'
  command_line   TEXT NOT NULL,
  config_text    TEXT NOT NULL,   -- the resolved configuration (for 'cycle': the vehicle YAML)
  ecosim_version TEXT NOT NULL,
  git_revision   TEXT NOT NULL,
  sumo_version   TEXT,            -- NULL for runs without SUMO
  seed           INTEGER,         -- NULL for runs without randomness
  started_at     TEXT NOT NULL,   -- ISO 8601 UTC
  finished_at    TEXT NOT NULL
);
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
)sql";

int user_version(SqliteDb& db) {
  SqliteStatement s(db, "PRAGMA user_version");
  return s.step() ? static_cast<int>(s.column_int(0)) : 0;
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
  db.exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion));
  tx.commit();
}

}  // namespace ecosim
