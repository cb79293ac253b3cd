// `ecosim cycle` end to end through the same entry point as the executable.
#include <sys/stat.h>

#include <vector>

#include "results/sqlite_db.hpp"
#include "support/cli_runner.hpp"
#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "support/unprivileged.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

using test::CliResult;
CliResult run(std::vector<std::string> args) { return test::run_ecosim(std::move(args)); }

TEST(CycleCommand, PrintsResultsForEachShippedCycle) {
  for (const char* name : {"udds", "hwfet", "us06"}) {
    const auto r = run({"cycle", name});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("distance"));
    EXPECT_THAT(r.out, HasSubstr("Wh/km"));
    EXPECT_THAT(r.out, HasSubstr("MPGe"));
    EXPECT_THAT(r.out, HasSubstr("SOC          90.00 %"));
    EXPECT_THAT(r.out, HasSubstr("motor_torque_saturated="));
  }
}

TEST(CycleCommand, WritesTheRunAndTraceToSqlite) {
  test::TempDir dir;
  const auto db_path = (dir.path() / "out.db").string();
  const auto r = run({"cycle", "udds", "--out", db_path});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("(run 1, 1369 steps)"));
  auto db = SqliteDb::open_read_only(db_path);
  SqliteStatement q(db,
                    "SELECT r.kind, r.config_text, c.cycle, (SELECT count(*) FROM powertrain_steps "
                    "WHERE run_id = r.run_id), (SELECT count(*) FROM run_files) "
                    "FROM runs r JOIN cycle_results c USING (run_id)");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_text(0), "cycle");
  EXPECT_THAT(q.column_text(1), HasSubstr("name: Leaf-40-like"));
  EXPECT_EQ(q.column_text(2), "udds");
  EXPECT_EQ(q.column_int(3), 1369);
  EXPECT_EQ(q.column_int(4), 6);  // vehicle YAML, four maps, the cycle
}

TEST(CycleCommand, BadVehicleYamlExitsWithTwoAndNamesTheSpot) {
  test::TempDir dir;
  const auto v = dir.write("v.yaml", "name: x\nmass_kg: heavy\n");
  const auto r = run({"cycle", "udds", "--vehicle", v.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("ecosim: error: " + v.string() +
                               ":2:10: mass_kg: expected a finite number, found 'heavy'"));
}

TEST(CycleCommand, MalformedOrUnknownKeysExitWithTwo) {
  test::TempDir dir;
  const auto bad = dir.write("bad.yaml", "name: x\nroad_load: {a_n: 1\n");
  auto r = run({"cycle", "udds", "--vehicle", bad.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(bad.string() + ":3:1: expected valid YAML"));
  const auto unknown = dir.write("unknown.yaml", "name: x\ncolour: red\n");
  r = run({"cycle", "udds", "--vehicle", unknown.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(unknown.string() + ":2:1: colour: expected one of the keys"));
}

TEST(CycleCommand, BadCycleFileExitsWithTwo) {
  test::TempDir dir;
  const auto c = dir.write("c.csv", "time_s,speed_mps\n0,0\n1,1\n1,2\n");
  const auto r = run({"cycle", c.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("c.csv:4: time_s: duplicate time 1"));
  EXPECT_EQ(run({"cycle", "no-such-cycle"}).code, 2);
}

TEST(CycleCommand, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run({"cycle"}).code, 2);
  EXPECT_EQ(run({"frobnicate"}).code, 2);
  EXPECT_EQ(run({"cycle", "udds", "--soc", "150"}).code, 2);
}

TEST(CycleCommand, HelpDocumentsEveryOption) {
  const auto r = run({"cycle", "--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* o : {"--vehicle", "--out", "--soc", "CYCLE"}) EXPECT_THAT(r.out, HasSubstr(o));
}

TEST(CycleCommand, ReadOnlyDatabaseFailsBeforeWorkAndKeepsData) {
  test::TempDir dir;
  const auto db_path = (dir.path() / "out.db").string();
  ASSERT_EQ(run({"cycle", "hwfet", "--out", db_path}).code, 0);
  chmod(db_path.c_str(), 0444);
  const int code = test::run_unprivileged([&] {
    return test::run_ecosim_plain({"cycle", "udds", "--out", db_path});
  });
  EXPECT_EQ(code, 1);
  // The earlier run is still there, and nothing of the refused one.
  auto db = SqliteDb::open_read_only(db_path);
  SqliteStatement q(db, "SELECT group_concat(cycle) FROM cycle_results");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_text(0), "hwfet");
}

}  // namespace
}  // namespace ecosim
