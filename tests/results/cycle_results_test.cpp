#include "results/cycle_results.hpp"

#include <sys/stat.h>

#include "results/results_schema.hpp"
#include "support/error_matchers.hpp"
#include "support/schema_drops.hpp"
#include "support/simple_vehicle.hpp"
#include "support/temp_dir.hpp"
#include "support/unprivileged.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

DriveCycle tiny_cycle() {
  DriveCycle c;
  c.name = "tiny";
  c.time_s = {0, 1, 2, 3};
  c.speed_mps = {0, 2, 4, 0};
  return c;
}

RunRecord record() {
  RunRecord r;
  r.kind = RunKind::Cycle;
  r.command_line = "ecosim cycle tiny";
  r.config_text = "name: simple\n";
  r.started_at = "2026-01-01T00:00:00.000Z";
  r.finished_at = "2026-01-01T00:00:01.000Z";
  r.files = {{"vehicle", "v.yaml", "name: simple\n"}};
  return r;
}

std::int64_t count(SqliteDb& db, const std::string& table) {
  SqliteStatement s(db, "SELECT count(*) FROM " + table);
  s.step();
  return s.column_int(0);
}

TEST(CycleResults, WritesRunSummaryAndTrace) {
  test::TempDir dir;
  const auto c = tiny_cycle();
  const auto r = simulate_cycle(test::simple_vehicle(), c, 50.0);
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  const auto id1 = write_cycle_results(db, record(), "simple", c, r);
  const auto id2 = write_cycle_results(db, record(), "simple", c, r);
  EXPECT_NE(id1, id2);
  EXPECT_EQ(count(db, "runs"), 2);
  EXPECT_EQ(count(db, "run_files"), 2);
  EXPECT_EQ(count(db, "cycle_results"), 2);
  EXPECT_EQ(count(db, "powertrain_steps"), 6);
  SqliteStatement q(
      db, "SELECT soc_end_pct, energy_j, diag_steps FROM cycle_results WHERE run_id = ?1");
  q.bind(1, id1);
  ASSERT_TRUE(q.step());
  EXPECT_DOUBLE_EQ(q.column_double(0), r.final_state.soc_pct);
  EXPECT_DOUBLE_EQ(q.column_double(1), r.final_state.energy_j);
  EXPECT_EQ(q.column_int(2), 3);
  SqliteStatement mode(db, "PRAGMA journal_mode");
  ASSERT_TRUE(mode.step());
  EXPECT_EQ(mode.column_text(0), "wal");
}

TEST(CycleResults, ReadOnlyDatabaseIsRefusedAndKeepsItsContents) {
  test::TempDir dir;
  const auto path = dir.path() / "r.db";
  {
    auto db = SqliteDb::open_for_writing(path);
    write_cycle_results(db, record(), "simple", tiny_cycle(),
                        simulate_cycle(test::simple_vehicle(), tiny_cycle(), 50.0));
  }
  chmod(path.c_str(), 0444);
  const int code = test::run_unprivileged([&] {
    try {
      SqliteDb::open_for_writing(path);
      return 1;
    } catch (const Error& e) {
      return std::string(e.what()).find("read-only") != std::string::npos ? 0 : 2;
    }
  });
  EXPECT_EQ(code, 0) << "1: opened for writing; 2: wrong message";
  auto ro = SqliteDb::open_read_only(path);
  EXPECT_EQ(count(ro, "runs"), 1);
}

TEST(CycleResults, NewerSchemaIsRefused) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  db.exec("PRAGMA user_version = 99");
  EXPECT_THROW_MSG(ensure_results_schema(db), Error, HasSubstr("schema version 99 is newer"));
}

// Issue 19 H: opening a newer ecosim's database for writing refuses it (an input error, exit 2)
// before changing a byte: it used to be switched to WAL first.
TEST(CycleResults, NewerSchemaIsRefusedBeforeItIsTouched) {
  test::TempDir dir;
  const auto path = dir.path() / "r.db";
  {
    auto db = SqliteDb::open_for_writing(path);
    ensure_results_schema(db);
    db.exec("PRAGMA journal_mode=DELETE; PRAGMA user_version = 99");
  }
  const std::string before = read_text_file(path);
  EXPECT_THROW_MSG(
      SqliteDb::open_for_writing(path), InputError,
      HasSubstr("found version 99 (written by a newer ecosim); it was left as it was"));
  EXPECT_EQ(read_text_file(path), before);
  EXPECT_FALSE(std::filesystem::exists(path.string() + "-wal"));
}

// What version 4 added (the campaigns of `ecosim eval`), removed again; its views read
// collisions.problem_scenario (version 3), so they go first.
int user_version(SqliteDb& db) {
  SqliteStatement v(db, "PRAGMA user_version");
  return v.step() ? static_cast<int>(v.column_int(0)) : -1;
}

// What versions 8 to 10 added (10 and 9, issue 32: the FSM's trace, the anatomy of ego
// collisions; 8, issue 30: the traction limit's and the energy balance's columns).
const std::string kDropVersion10 = test::kDropSchema10;
const std::string kDropVersion9 = kDropVersion10 + test::kDropSchema9;
const std::string kDropVersion8 = kDropVersion9 + test::kDropSchema8;

// What versions 7 and 8 added (7, issue 23: the fleet's tables and view).
const std::string kDropVersion7 =
    kDropVersion8 + "DROP VIEW cell_fleet; DROP TABLE fleet_cars; DROP TABLE fleet_energy; ";

// What versions 4 to 8 added (5: the kinetic energy column and the views' energy columns; 6: the
// add-on's column; 7: the fleet's; 8: the energy balance's).
const std::string kDropVersion4 = kDropVersion7 +
                                  "DROP TABLE campaign_cells; DROP TABLE campaigns; "
                                  "ALTER TABLE episodes DROP COLUMN kinetic_energy_change_j; "
                                  "ALTER TABLE episodes DROP COLUMN ego_addon_aborts; ";

// A version-9 database gains the FSM's trace table (no rows for its episodes).
TEST(CycleResults, VersionNineIsUpgradedToTheFsmTrace) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  db.exec(kDropVersion10 + "PRAGMA user_version = 9");
  EXPECT_THROW(db.exec("SELECT mode FROM fsm_steps"), Error);
  ensure_results_schema(db);
  db.exec(
      "SELECT mode_before, mode, p1, p2, p3l, p3r, p4l, p4c, p4r, p5, p6l, p6r, d_fc_m, "
      "a_acc_mps2, a_l_mps2, a_r_mps2, a_wanted_mps2 FROM fsm_steps");
  EXPECT_EQ(user_version(db), kResultsSchemaVersion);
}

// A version-8 database gains the anatomy's columns of the collisions (NULL in its rows).
TEST(CycleResults, VersionEightIsUpgradedToTheCollisionAnatomy) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  db.exec(kDropVersion9 + "PRAGMA user_version = 8");
  EXPECT_THROW(db.exec("SELECT mover FROM collisions"), Error);
  ensure_results_schema(db);
  db.exec(
      "SELECT mover, change_steps_apart, rear_end, other_level, ego_action, ego_mode, "
      "ego_change_step, ego_change_action, ego_change_mode, change_of, change_step, "
      "change_front_gap_m, change_front_closing_mps, change_rear_gap_m, "
      "change_rear_closing_mps FROM collisions");
  EXPECT_EQ(user_version(db), kResultsSchemaVersion);
}

// A version-7 database gains the columns of the traction limit and the energy balance (NULL in its
// episodes) and the views that sum them.
TEST(CycleResults, VersionSevenIsUpgradedToTheEnergyBalanceColumns) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  db.exec(kDropVersion8 + "PRAGMA user_version = 7");
  EXPECT_THROW(db.exec("SELECT balance_violations FROM episodes"), Error);
  ensure_results_schema(db);
  db.exec(
      "SELECT limit_cut_steps, limit_cut_mps, cars_limit_cut_steps, cars_limit_cut_mps, "
      "balance_violations, cars_balance_violations FROM episodes");
  db.exec("SELECT commanded_speed_mps, accel_mps2 FROM ego_steps");
  db.exec("SELECT limit_cut_steps, cars_limit_cut_steps, balance_violations FROM cell_metrics");
  EXPECT_EQ(user_version(db), kResultsSchemaVersion);
}

// A version-5 database (no episodes.ego_addon_aborts, issue 20) gains the column and the views'.
TEST(CycleResults, VersionFiveIsUpgradedToTheAddOnsColumn) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  db.exec(kDropVersion7 +
          "ALTER TABLE episodes DROP COLUMN ego_addon_aborts; PRAGMA user_version = 5");
  ensure_results_schema(db);
  db.exec("SELECT ego_addon_aborts FROM episodes");
  db.exec("SELECT addon_aborts FROM cell_metrics");
  EXPECT_EQ(user_version(db), kResultsSchemaVersion);
}

// A version-6 database gains the fleet's tables and view (issue 23); its episodes have no rows.
TEST(CycleResults, VersionSixIsUpgradedToTheFleetsTables) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  db.exec(kDropVersion7 + "PRAGMA user_version = 6");
  EXPECT_THROW(db.exec("SELECT * FROM fleet_energy"), Error);
  ensure_results_schema(db);
  db.exec("SELECT fleet, vehicles, removed, distance_m, energy_j, mpge FROM fleet_energy");
  db.exec("SELECT vehicle, level, removed_step FROM fleet_cars");
  db.exec("SELECT mpge, mpge_half FROM cell_fleet");
  EXPECT_EQ(user_version(db), kResultsSchemaVersion);
}

// A version-2 database (no collisions.problem_scenario) is upgraded in place to the current one.
TEST(CycleResults, OlderSchemaIsUpgradedInPlace) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  db.exec(kDropVersion4 +
          "ALTER TABLE collisions DROP COLUMN problem_scenario; PRAGMA user_version = 2");
  EXPECT_THROW(db.exec("SELECT problem_scenario FROM collisions"), Error);
  EXPECT_THROW(db.exec("SELECT * FROM cell_metrics"), Error);
  ensure_results_schema(db);
  db.exec("SELECT problem_scenario FROM collisions");
  db.exec("SELECT * FROM cell_metrics");
  EXPECT_EQ(user_version(db), kResultsSchemaVersion);
}

// A version-3 database (no campaigns) gains the campaign tables and views.
TEST(CycleResults, VersionThreeIsUpgradedToCampaigns) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  db.exec(kDropVersion4 + "PRAGMA user_version = 3");
  EXPECT_THROW(db.exec("SELECT * FROM campaigns"), Error);
  ensure_results_schema(db);
  EXPECT_EQ(count(db, "campaigns"), 0);
  EXPECT_EQ(count(db, "campaign_cells"), 0);
  EXPECT_EQ(count(db, "cell_metrics"), 0);
  EXPECT_EQ(user_version(db), kResultsSchemaVersion);
}

TEST(CycleResults, FailedWriteLeavesNothingHalfWritten) {
  test::TempDir dir;
  auto db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  auto run = record();
  run.files.push_back(run.files.front());  // duplicate (run_id, role): the insert fails
  EXPECT_THROW(write_cycle_results(db, run, "simple", tiny_cycle(),
                                   simulate_cycle(test::simple_vehicle(), tiny_cycle(), 50.0)),
               Error);
  EXPECT_EQ(count(db, "runs"), 0);
  EXPECT_EQ(count(db, "powertrain_steps"), 0);
}

}  // namespace
}  // namespace ecosim
