// `ecosim eval` end to end on the shipped scenario with real SUMO: common random numbers across
// the policies under test, cells independent of the campaign around them and of the workers,
// reruns and resumption, checks with their exit code and JUnit report, bad input.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "eval/campaign.hpp"
#include "results/sqlite_db.hpp"
#include "support/cli_runner.hpp"
#include "support/db_dump.hpp"
#include "support/error_matchers.hpp"
#include "support/kill_run.hpp"
#include "support/scenario_builder.hpp"
#include "support/temp_dir.hpp"
#include "util/data_dir.hpp"

namespace ecosim {
namespace {
using test::count_rows;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kCells = 12;  // 3 policies x 2 environments x 2 densities
constexpr int kEpisodes = 4;

const std::string kAllCells = "  - {policies: [a, b, c], environments: [level0, mixed]}\n";

// The test campaign: a random ego (a), one that keeps its speed and lane (b) and the level-0 rule
// (c), in level-0 traffic and in traffic half of which drives at random, at n_c = 0 and 8.
std::string campaign_text(const std::string& cells = kAllCells, const std::string& extra = "",
                          const std::string& cars = "[0, 8]", int episodes = kEpisodes) {
  return "scenario: " + test::shipped_scenario().string() +
         "\nexperiment: " + test::level0_experiment().string() +
         "\nepisode_steps: 30\n"
         "episodes_per_cell: " +
         std::to_string(episodes) + "\ncars: " + cars +
         "\n"
         "policies: {a: random, b: 'constant:maintain', c: level0}\n"
         "environments:\n"
         "  level0: {mix: {level0: 1, level1: 0, level2: 0}}\n"
         "  mixed: {mix: {level0: 0.5, level1: 0.5, level2: 0}, policies: {level1: random}}\n"
         "cells:\n" +
         cells + "record: {steps: all}\n" + extra;
}

std::vector<std::string> eval_args(const std::filesystem::path& campaign,
                                   const std::filesystem::path& db) {
  return {"eval", campaign.string(), "--out", db.string(), "--quiet"};
}

// Every row of `table` joined to its cell, ordered by (policy, environment, cars) and `order`,
// every column but run_id, REAL values by their exact bits. A cell's rows compare equal across
// databases whatever its run_id.
std::string cell_dump(const std::filesystem::path& path, const std::string& table,
                      const std::string& order, const std::string& where = "1") {
  auto db = SqliteDb::open_read_only(path);
  SqliteStatement q(db, "SELECT c.policy, c.environment, c.cars, t.* FROM " + table +
                            " t JOIN campaign_cells c ON c.run_id = t.run_id WHERE " + where +
                            " ORDER BY c.policy, c.environment, c.cars, " + order);
  std::string out;
  while (q.step()) {
    for (int i = 0; i < q.column_count(); ++i) {
      if (q.column_name(i) == "run_id") continue;
      if (q.column_is_real(i)) {
        const double d = q.column_double(i);
        std::uint64_t bits = 0;
        std::memcpy(&bits, &d, sizeof d);
        out += std::to_string(d) + "#" + std::to_string(bits);
      } else if (q.column_is_null(i)) {
        out += "NULL";
      } else {
        out += q.column_text(i);
      }
      out += '|';
    }
    out += '\n';
  }
  return out;
}

std::string all_cells(const std::filesystem::path& db, const std::string& where = "1") {
  return cell_dump(db, "episodes", "t.episode", where) +
         cell_dump(db, "vehicle_steps", "t.episode, t.step, t.vehicle", where) +
         cell_dump(db, "ego_steps", "t.episode, t.step", where) +
         cell_dump(db, "collisions", "t.episode, t.step, t.vehicle_a, t.vehicle_b", where);
}

std::string cell_where(const std::string& policy, const std::string& env, int cars) {
  return "c.policy = '" + policy + "' AND c.environment = '" + env +
         "' AND c.cars = " + std::to_string(cars);
}

std::int64_t run_of(const std::filesystem::path& db, const std::string& policy,
                    const std::string& env, int cars) {
  return count_rows(db,
                    "SELECT run_id FROM campaign_cells c WHERE " + cell_where(policy, env, cars));
}

std::string run_ids(const std::filesystem::path& db) {
  auto d = SqliteDb::open_read_only(db);
  SqliteStatement q(d,
                    "SELECT group_concat(run_id, ',') FROM (SELECT run_id FROM campaign_cells "
                    "ORDER BY position)");
  return q.step() ? q.column_text(0) : "";
}

// The rows of one cell's run in `sql`, with ?1 its run_id, as text.
std::string rows(const std::filesystem::path& path, const std::string& sql, std::int64_t run) {
  auto db = SqliteDb::open_read_only(path);
  SqliteStatement q(db, sql);
  q.bind(1, run);
  std::string out;
  while (q.step()) {
    for (int i = 0; i < q.column_count(); ++i) {
      if (q.column_is_real(i)) {
        const double d = q.column_double(i);
        std::uint64_t bits = 0;
        std::memcpy(&bits, &d, sizeof d);
        out += std::to_string(bits);
      } else {
        out += q.column_is_null(i) ? "NULL" : q.column_text(i);
      }
      out += '|';
    }
    out += '\n';
  }
  return out;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(EvalCommand, EndToEndStoresEveryCellAsARun) {
  test::TempDir dir;
  const auto campaign = dir.write("c.yaml", campaign_text());
  const auto db = dir.path() / "r.db";
  auto args = eval_args(campaign, db);
  args.pop_back();  // with the table
  const auto r = test::run_ecosim(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("campaign 'c' (1): 12 cells x 4 episodes, 48 episodes to run "
                               "(seed 1, 1 worker)"));
  EXPECT_THAT(r.out, HasSubstr("results: " + db.string() + " (campaign 1; table cell_metrics)"));
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM campaigns WHERE finished_at IS NOT NULL AND "
                       "episodes_per_cell = 4 AND name = 'c'"),
            1);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM runs WHERE kind = 'eval' AND finished_at IS NOT "
                       "NULL AND sumo_version LIKE 'SUMO 1.15%'"),
            kCells);
  EXPECT_EQ(count_rows(db, "SELECT count(DISTINCT run_id) FROM campaign_cells"), kCells);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), kCells * kEpisodes);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM cell_metrics WHERE episodes = 4"), kCells);
  // The positions follow the file: a, b, c; level0 before mixed; n_c = 0 before 8.
  EXPECT_EQ(
      count_rows(db, "SELECT position FROM campaign_cells c WHERE " + cell_where("b", "mixed", 8)),
      7);
  // Each cell's episodes have its density, its ego policy and its seed, the density's.
  for (int cars : {0, 8}) {
    const auto seed = static_cast<long long>(cell_seed(1, cars));
    EXPECT_EQ(count_rows(db,
                         "SELECT count(*) FROM runs r JOIN campaign_cells c USING (run_id) "
                         "WHERE c.cars = " +
                             std::to_string(cars) + " AND r.seed = " + std::to_string(seed)),
              6);
    EXPECT_EQ(count_rows(db,
                         "SELECT count(*) FROM episodes e JOIN campaign_cells c USING (run_id) "
                         "WHERE e.cars = c.cars AND c.cars = " +
                             std::to_string(cars) + " AND e.run_seed = " + std::to_string(seed)),
              6 * kEpisodes);
  }
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM episodes e JOIN campaign_cells c USING (run_id) "
                       "WHERE e.policy = CASE c.policy WHEN 'a' THEN 'random' WHEN 'b' THEN "
                       "'constant:maintain' ELSE 'level0' END"),
            kCells * kEpisodes);
  // Energy beside the mean of per-episode MPGe (schema 5): the cell's total distance over its
  // total energy, with and without the kinetic energy change, and the undefined episodes.
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM cell_metrics m WHERE mpge_undefined_episodes = "
                       "(SELECT count(*) FROM cell_episodes e WHERE e.campaign_id = m.campaign_id "
                       "AND e.policy = m.policy AND e.environment = m.environment AND e.cars = "
                       "m.cars AND e.mpge IS NULL)"),
            kCells);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM cell_metrics m WHERE abs(mpge_total - (SELECT "
                       "75395.9 * sum(distance) / sum(energy) FROM cell_episodes e WHERE "
                       "e.campaign_id = m.campaign_id AND e.policy = m.policy AND e.environment = "
                       "m.environment AND e.cars = m.cars)) < 0.01 * mpge_total"),
            kCells);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM cell_metrics WHERE mpge_ke_corrected > 0"),
            kCells);
  // An episode that ends slower than it started had kinetic energy to spend: its corrected energy
  // is larger than the battery's.
  EXPECT_GT(count_rows(db,
                       "SELECT count(*) FROM episodes e JOIN runs r USING (run_id) WHERE "
                       "kinetic_energy_change_j < 0"),
            0);
  // The level-0 rule and a constant ego never change lane; the random ego does.
  EXPECT_EQ(count_rows(db, "SELECT sum(lane_changes) FROM cell_metrics WHERE policy <> 'a'"), 0);
  EXPECT_GT(count_rows(db, "SELECT min(lane_changes) FROM cell_metrics WHERE policy = 'a'"), 0);
}

// Issue 19 G: two campaigns that share a cell, run at once on one database, raced on the shared
// run (a raw UNIQUE-constraint error after duplicate work). The run is claimed per run now: the
// second is refused before it works, naming the run and the process that holds it.
TEST(EvalCommand, ASecondCampaignSharingACellIsRefusedBeforeWorking) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  const std::string cell = "  - {policies: [c], environments: [level0]}\n";
  const auto first = dir.write("one.yaml", "name: one\n" + campaign_text(cell, "", "[8]", 400));
  const auto second = dir.write(
      "two.yaml", "name: two\n" + campaign_text(cell + "  - {policies: [b], environments: "
                                                       "[level0]}\n",
                                                "", "[8]", 400));
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) _exit(test::run_ecosim_plain(eval_args(first, db)));
  ASSERT_TRUE(test::wait_for_rows(db, "episodes", 1));
  const auto r = test::run_ecosim(eval_args(second, db));
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("run 1 is being written by another ecosim process (pid"));
  // The second did no work: every stored episode is the first campaign's.
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), 400);
  // Once the first is done, the second runs and reuses the shared cell's 400 episodes.
  EXPECT_EQ(test::run_ecosim(eval_args(second, db)).code, 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), 800);
}

TEST(EvalCommand, PoliciesMeetTheSameTrafficAtTheSameDensity) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  ASSERT_EQ(test::run_ecosim(eval_args(dir.write("c.yaml", campaign_text()), db)).code, 0);
  const std::string start =
      "SELECT episode, run_seed, cars, cars_level0, cars_level1, cars_level2, soc_start_pct "
      "FROM episodes WHERE run_id = ?1 ORDER BY episode";
  const std::string step0 =
      "SELECT episode, vehicle, level, x, y, angle, edge, lane, ring_pos_m, speed_mps FROM "
      "vehicle_steps WHERE run_id = ?1 AND step = 0 ORDER BY episode, vehicle";
  const std::string traffic1 =
      "SELECT episode, vehicle, action FROM vehicle_steps WHERE run_id = ?1 AND step = 1 AND "
      "vehicle > 0 ORDER BY episode, vehicle";
  for (const std::string env : {"level0", "mixed"}) {
    for (int cars : {0, 8}) {
      SCOPED_TRACE(env + " " + std::to_string(cars));
      const auto a = run_of(db, "a", env, cars), b = run_of(db, "b", env, cars),
                 c = run_of(db, "c", env, cars);
      ASSERT_EQ(std::set<std::int64_t>({a, b, c}).size(), 3u);
      ASSERT_EQ(count_rows(db, "SELECT count(*) FROM episodes WHERE run_id = " + std::to_string(a)),
                kEpisodes);
      EXPECT_EQ(rows(db, start, a), rows(db, start, b));
      EXPECT_EQ(rows(db, start, a), rows(db, start, c));
      EXPECT_EQ(rows(db, step0, a), rows(db, step0, b));
      EXPECT_EQ(rows(db, step0, a), rows(db, step0, c));
      EXPECT_EQ(count_rows(db, "SELECT count(*) FROM vehicle_steps WHERE step = 0 AND run_id = " +
                                   std::to_string(a)),
                kEpisodes * (cars + 1));
      EXPECT_EQ(rows(db, traffic1, a), rows(db, traffic1, b));
      EXPECT_EQ(rows(db, traffic1, a), rows(db, traffic1, c));
    }
  }
  // The episodes of one cell differ from each other (SOC and placements are drawn per episode).
  EXPECT_EQ(count_rows(db, "SELECT count(DISTINCT soc_start_pct) FROM episodes WHERE run_id = " +
                               std::to_string(run_of(db, "a", "mixed", 8))),
            kEpisodes);
  // The mixed traffic has level-1 cars that drive at random: their actions vary, yet each draws
  // from its own stream, so that a random ego (which draws every step) and a constant one (which
  // draws nothing) leave them the same draws at every step both episodes reach. What is recorded
  // is what was carried out: where the ego's other path changed a car's mask (a car alongside, a
  // speed at its bound), the same draw is carried out as maintain (0) in one of the two.
  const auto a = run_of(db, "a", "mixed", 8), b = run_of(db, "b", "mixed", 8);
  const std::string level1 =
      "SELECT count(*), count(DISTINCT x.action), sum(x.action = y.action OR x.action = 0 OR "
      "y.action = 0) FROM vehicle_steps x "
      "JOIN vehicle_steps y ON y.episode = x.episode AND y.step = x.step AND y.vehicle = x.vehicle "
      "WHERE x.run_id = " +
      std::to_string(a) + " AND y.run_id = " + std::to_string(b) +
      " AND x.level = 1 AND x.step > 0";
  auto rdb = SqliteDb::open_read_only(db);
  SqliteStatement q(rdb, level1);
  ASSERT_TRUE(q.step());
  EXPECT_GT(q.column_int(0), 50);  // level-1 car decisions compared
  EXPECT_GE(q.column_int(1), 4);   // of several different actions
  EXPECT_EQ(q.column_int(2), q.column_int(0));
  // While the egos themselves act differently.
  EXPECT_GT(count_rows(db, "SELECT count(*) FROM ego_steps WHERE action <> 0 AND run_id = " +
                               std::to_string(a)),
            0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM ego_steps WHERE action <> 0 AND run_id = " +
                               std::to_string(b)),
            0);
  EXPECT_NE(rows(db,
                 "SELECT episode, step, x, speed_mps FROM vehicle_steps WHERE run_id = ?1 "
                 "AND vehicle = 0 ORDER BY episode, step",
                 a),
            rows(db,
                 "SELECT episode, step, x, speed_mps FROM vehicle_steps WHERE run_id = ?1 "
                 "AND vehicle = 0 ORDER BY episode, step",
                 b));
  // Other densities draw other episodes.
  EXPECT_NE(rows(db, "SELECT soc_start_pct FROM episodes WHERE run_id = ?1 ORDER BY episode",
                 run_of(db, "a", "mixed", 0)),
            rows(db, "SELECT soc_start_pct FROM episodes WHERE run_id = ?1 ORDER BY episode", a));
}

TEST(EvalCommand, ACellIsTheSameAloneOrInTheWholeCampaign) {
  test::TempDir dir;
  const auto all = dir.path() / "all.db", one = dir.path() / "one.db";
  ASSERT_EQ(test::run_ecosim(eval_args(dir.write("all.yaml", campaign_text()), all)).code, 0);
  // Only (b, mixed, 8), so that its worker's simulator has run nothing before.
  const auto alone = dir.write(
      "one.yaml", campaign_text("  - {policies: [b], environments: [mixed]}\n", "", "[8]"));
  ASSERT_EQ(test::run_ecosim(eval_args(alone, one)).code, 0);
  EXPECT_EQ(count_rows(one, "SELECT count(*) FROM campaign_cells"), 1);
  const std::string cell = cell_where("b", "mixed", 8);
  const std::string expected = all_cells(all, cell);
  ASSERT_EQ(count_rows(all,
                       "SELECT count(*) FROM episodes e JOIN campaign_cells c USING (run_id) "
                       "WHERE " +
                           cell),
            kEpisodes);
  EXPECT_EQ(all_cells(one), expected);
  EXPECT_THAT(expected, HasSubstr("b|mixed|8|"));
  // And the random ego's cell, which follows other cells in the whole campaign.
  const auto alone_a = dir.write(
      "a.yaml", campaign_text("  - {policies: [a], environments: [mixed, level0]}\n", "", "[8]"));
  ASSERT_EQ(test::run_ecosim(eval_args(alone_a, dir.path() / "a.db")).code, 0);
  EXPECT_EQ(all_cells(dir.path() / "a.db"), all_cells(all, "c.policy = 'a' AND c.cars = 8"));
}

TEST(EvalCommand, WorkersAndShardsGiveTheSameTables) {
  test::TempDir dir;
  const auto campaign = dir.write("c.yaml", campaign_text());
  const auto one = dir.path() / "one.db", two = dir.path() / "two.db";
  ASSERT_EQ(test::run_ecosim(eval_args(campaign, one)).code, 0);
  auto args = eval_args(campaign, two);
  args.insert(args.end(), {"--workers", "2"});
  const auto r = test::run_ecosim(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string expected = all_cells(one);
  ASSERT_EQ(count_rows(two, "SELECT count(*) FROM episodes"), kCells * kEpisodes);
  EXPECT_EQ(all_cells(two), expected);
  EXPECT_EQ(count_rows(two, "SELECT count(*) FROM runs WHERE finished_at IS NULL"), 0);
  EXPECT_EQ(count_rows(two, "SELECT count(*) FROM campaigns WHERE finished_at IS NULL"), 0);
  // Two "machines", each with half of every cell's episodes, into one database.
  const auto shards = dir.path() / "shards.db";
  for (const char* shard : {"1/2", "0/2"}) {
    auto a = eval_args(campaign, shards);
    a.insert(a.end(), {"--shard", shard});
    ASSERT_EQ(test::run_ecosim(a).code, 0);
    if (std::string(shard) == "1/2") {
      EXPECT_EQ(count_rows(shards, "SELECT count(*) FROM episodes WHERE episode % 2 = 1"),
                kCells * kEpisodes / 2);
      EXPECT_EQ(count_rows(shards, "SELECT count(*) FROM episodes WHERE episode % 2 = 0"), 0);
      EXPECT_EQ(count_rows(shards, "SELECT count(*) FROM campaigns WHERE finished_at IS NULL"), 1);
    }
  }
  EXPECT_EQ(all_cells(shards), expected);
  EXPECT_EQ(count_rows(shards, "SELECT count(*) FROM campaigns WHERE finished_at IS NULL"), 0);
}

TEST(EvalCommand, RerunAddsNothingAndMoreEpisodesContinueTheSameRuns) {
  test::TempDir dir;
  const auto campaign = dir.write("c.yaml", campaign_text());
  const auto db = dir.path() / "r.db";
  ASSERT_EQ(test::run_ecosim(eval_args(campaign, db)).code, 0);
  const std::string first = all_cells(db);
  const std::string ids = run_ids(db);
  ASSERT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), kCells * kEpisodes);

  auto again = eval_args(campaign, db);
  again.pop_back();  // not quiet: says what it does
  auto r = test::run_ecosim(again);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("campaign 'c' (1) (continuing): 12 cells x 4 episodes, 0 episodes "
                               "to run"));
  EXPECT_EQ(all_cells(db), first);
  EXPECT_EQ(run_ids(db), ids);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), kCells);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM campaigns"), 1);

  auto more = eval_args(campaign, db);
  more.insert(more.end(), {"--episodes-per-cell", "6"});
  r = test::run_ecosim(more);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(run_ids(db), ids);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), kCells);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM campaigns"), 1);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), kCells * 6);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM cell_metrics WHERE episodes = 6 AND "
                       "episodes_planned = 6"),
            kCells);
  EXPECT_EQ(count_rows(db, "SELECT episodes_per_cell FROM campaigns"), 6);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM campaigns WHERE finished_at IS NULL"), 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs WHERE finished_at IS NULL"), 0);
  // The first four episodes are untouched, and all six equal a fresh six-episode campaign's.
  EXPECT_EQ(all_cells(db, "t.episode < 4"), first);
  const auto fresh = dir.path() / "fresh.db";
  ASSERT_EQ(
      test::run_ecosim(
          eval_args(dir.write("fresh.yaml", campaign_text(kAllCells, "", "[0, 8]", 6)), fresh))
          .code,
      0);
  EXPECT_EQ(all_cells(db), all_cells(fresh));

  // Fewer episodes than stored: nothing runs, and the metrics count only the first two.
  auto fewer = eval_args(campaign, db);
  fewer.insert(fewer.end(), {"--episodes-per-cell", "2"});
  ASSERT_EQ(test::run_ecosim(fewer).code, 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), kCells * 6);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM cell_metrics WHERE episodes = 2"), kCells);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM cell_episodes"), kCells * 2);
}

TEST(EvalCommand, AKilledCampaignResumesToTheSameResult) {
  test::TempDir dir;
  constexpr int kMany = 20;
  const auto campaign = dir.write("c.yaml", campaign_text(kAllCells, "", "[0, 8]", kMany));
  const auto db = dir.path() / "killed.db";
  const auto args = eval_args(campaign, db);
  ASSERT_TRUE(test::kill_once_episodes_stored(args, db, 3))
      << "the campaign finished before it was killed";
  const long long stored = count_rows(db, "SELECT count(*) FROM episodes");
  ASSERT_GE(stored, 3);
  ASSERT_LT(stored, kCells * kMany);
  // Every stored episode is whole and the file is sound.
  {
    auto rdb = SqliteDb::open_read_only(db);
    SqliteStatement q(rdb, "PRAGMA integrity_check");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.column_text(0), "ok");
  }
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM episodes e WHERE steps <> (SELECT count(*) FROM "
                       "ego_steps s WHERE s.run_id = e.run_id AND s.episode = e.episode) OR "
                       "cars + 1 <> (SELECT count(*) FROM vehicle_steps v WHERE v.run_id = "
                       "e.run_id AND v.episode = e.episode AND v.step = 0)"),
            0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM campaigns WHERE finished_at IS NULL"), 1);

  auto resume = args;
  resume.pop_back();
  const auto r = test::run_ecosim(resume);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("(continuing): 12 cells x 20 episodes, " +
                               std::to_string(kCells * kMany - stored) + " episodes to run"));
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM campaigns WHERE finished_at IS NULL"), 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), kCells);
  const auto fresh = dir.path() / "fresh.db";
  ASSERT_EQ(test::run_ecosim(eval_args(campaign, fresh)).code, 0);
  EXPECT_EQ(all_cells(db), all_cells(fresh));
}

// A passing check: the level-0 ego never changes lane. A failing one: the random ego does.
const std::string kPass =
    "  - {name: level-0 keeps its lane, policy: c, environment: level0, cars: 0,"
    " metric: lane_changes, statistic: estimate, max: 0}\n";
const std::string kFail =
    "  - {name: random keeps its lane, policy: a, environment: level0, cars: 0,"
    " metric: lane_changes, statistic: estimate, max: 0}\n";

TEST(EvalCommand, AFailingCheckExitsWithThreeAndWritesJunit) {
  test::TempDir dir;
  const auto campaign = dir.write("c.yaml", campaign_text(kAllCells, "checks:\n" + kPass + kFail));
  const auto db = dir.path() / "r.db";
  const auto junit = dir.path() / "out" / "checks.xml";
  std::filesystem::create_directories(junit.parent_path());
  auto args = eval_args(campaign, db);
  args.insert(args.end(), {"--check", "--junit", junit.string()});
  const auto r = test::run_ecosim(args);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_THAT(r.out, HasSubstr("check: level-0 keeps its lane (lane_changes, estimate <= 0): "
                               "pass, 0 from 4 episodes"));
  EXPECT_THAT(r.out,
              HasSubstr("check: random keeps its lane (lane_changes, estimate <= 0): FAIL, "));
  EXPECT_THAT(r.out, HasSubstr("check: energy_balance (every vehicle-step: battery energy >= "
                               "kinetic energy change + road-load work): pass, 0 violating "
                               "vehicle-steps in 48 episodes"));
  EXPECT_THAT(r.out, HasSubstr("checks: 2 passed, 1 failed (JUnit report: " + junit.string()));
  ASSERT_TRUE(std::filesystem::exists(junit));
  const std::string x = read_file(junit);
  EXPECT_THAT(x, HasSubstr("<testsuite name=\"ecosim eval c\" tests=\"3\" failures=\"1\""));
  EXPECT_THAT(x, HasSubstr("name=\"energy_balance\"/>"));
  EXPECT_THAT(x, HasSubstr("name=\"level-0 keeps its lane\"/>"));
  EXPECT_THAT(x, HasSubstr("name=\"random keeps its lane\">\n      <failure message=\"random keeps "
                           "its lane (lane_changes, estimate &lt;= 0): FAIL"));
  // The episodes are stored all the same.
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), kCells * kEpisodes);
}

// A campaign in the world without the traction limit (kinematics.powertrain_limit none), whose ego
// hard-accelerates: its battery makes energy, so --check fails on the energy balance, though the
// campaign's own check passes; the same campaign with the limit passes.
TEST(EvalCommand, AViolatedEnergyBalanceFailsTheCheck) {
  test::TempDir dir;
  std::string base = read_file(test::level0_experiment());
  const std::string rel = "../../data/";  // the vehicle, relative to the file's folder
  base.replace(base.find(rel), rel.size(), data_dir().string() + "/");
  const auto run = [&](const std::string& limit) {
    const auto experiment = dir.write("exp-" + limit + ".yaml",
                                      base + "kinematics: {powertrain_limit: " + limit + "}\n");
    std::string text =
        campaign_text("  - {policies: [h], environments: [level0]}\n",
                      "checks:\n  - {name: h, policy: h, environment: level0, "
                      "cars: 0, metric: lane_changes, statistic: estimate, max: 0}\n",
                      "[0]");
    text.replace(text.find(test::level0_experiment().string()),
                 test::level0_experiment().string().size(), experiment.string());
    const std::string policies = "policies: {a: random";
    text.replace(text.find(policies), policies.size(),
                 "policies: {h: 'constant:hard_accelerate', a: random");
    const auto db = dir.path() / (limit + ".db");
    auto args = eval_args(dir.write("c-" + limit + ".yaml", text), db);
    args.push_back("--check");
    return test::run_ecosim(args);
  };
  const auto none = run("none");
  EXPECT_EQ(none.code, 3) << none.err;
  EXPECT_THAT(none.out, HasSubstr("check: energy_balance"));
  EXPECT_THAT(none.out, HasSubstr("FAIL, "));
  EXPECT_THAT(none.out, HasSubstr("(most in h / level0 / n_c = 0: "));
  EXPECT_THAT(none.out, HasSubstr("checks: 1 passed, 1 failed"));
  const auto all = run("all");
  EXPECT_EQ(all.code, 0) << all.err;
  EXPECT_THAT(all.out, HasSubstr("checks: 2 passed, 0 failed"));
}

TEST(EvalCommand, PassingChecksExitWithZeroAndJunitBesideTheDatabase) {
  test::TempDir dir;
  const auto campaign = dir.write(
      "c.yaml",
      campaign_text("  - {policies: [c], environments: [level0]}\n", "checks:\n" + kPass, "[0]"));
  const auto db = dir.path() / "r.db";
  auto args = eval_args(campaign, db);
  args.push_back("--check");
  const auto r = test::run_ecosim(args);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("checks: 2 passed, 0 failed"));
  EXPECT_THAT(r.out, Not(HasSubstr("FAIL")));
  const auto junit = dir.path() / "r.db.checks.xml";
  ASSERT_TRUE(std::filesystem::exists(junit));
  EXPECT_THAT(read_file(junit), HasSubstr("tests=\"2\" failures=\"0\""));
  EXPECT_THAT(read_file(junit), Not(HasSubstr("<failure")));
  // Without --check the same campaign does not evaluate its checks.
  std::filesystem::remove(junit);
  const auto plain = test::run_ecosim(eval_args(campaign, db));
  EXPECT_EQ(plain.code, 0);
  EXPECT_THAT(plain.out, Not(HasSubstr("check")));
  EXPECT_FALSE(std::filesystem::exists(junit));
}

TEST(EvalCommand, CheckWithoutChecksExitsWithTwoBeforeAnyRow) {
  test::TempDir dir;
  const auto campaign = dir.write("c.yaml", campaign_text());
  const auto db = dir.path() / "r.db";
  auto args = eval_args(campaign, db);
  args.push_back("--check");
  const auto r = test::run_ecosim(args);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(campaign.string() + ": checks: expected at least one check for "
                                                   "--check, found none"));
  EXPECT_FALSE(std::filesystem::exists(db));
}

TEST(EvalCommand, BadInputExitsWithTwoBeforeAnyRow) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  // An unknown policy name in cells.
  const auto bad =
      dir.write("bad.yaml", campaign_text("  - {policies: [a, nope], environments: [level0]}\n"));
  auto r = test::run_ecosim(eval_args(bad, db));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(bad.string() + ":"));
  EXPECT_THAT(r.err, HasSubstr("cells[0].policies: expected a name from policies (a, b, c), "
                               "found 'nope'"));
  EXPECT_FALSE(std::filesystem::exists(db));
  // No results database at all.
  const auto no_out = dir.write("no-out.yaml", campaign_text(kAllCells, "", "[0]"));
  r = test::run_ecosim({"eval", no_out.string(), "--quiet"});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("record.out: expected a results database (or --out FILE)"));
  // Into an existing database: nothing is added.
  const auto good = dir.write("good.yaml", campaign_text(kAllCells, "", "[0]", 1));
  ASSERT_EQ(test::run_ecosim(eval_args(good, db)).code, 0);
  const std::string before = all_cells(db);
  ASSERT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 6);
  r = test::run_ecosim(eval_args(bad, db));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 6);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM campaigns"), 1);
  EXPECT_EQ(all_cells(db), before);
  // A missing campaign file.
  r = test::run_ecosim(eval_args(dir.path() / "missing.yaml", db));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing.yaml"));
}

// Two cells that are the same run (the same policy under two names) share its episodes: they are
// run once, and both cells report them.
TEST(EvalCommand, TwoNamesForOnePolicyShareOneRun) {
  test::TempDir dir;
  const auto campaign =
      dir.write("c.yaml", "scenario: " + test::shipped_scenario().string() +
                              "\nexperiment: " + test::level0_experiment().string() +
                              "\nepisode_steps: 30\nepisodes_per_cell: 3\ncars: [0, 8]\n"
                              "policies: {c: level0, same: level0}\n"
                              "environments:\n"
                              "  level0: {mix: {level0: 1, level1: 0, level2: 0}}\n"
                              "cells:\n"
                              "  - {policies: [c, same], environments: [level0]}\n");
  const auto db = dir.path() / "r.db";
  for (int workers : {1, 2}) {
    SCOPED_TRACE(workers);
    std::filesystem::remove(db);
    auto args = eval_args(campaign, db);
    args.pop_back();
    args.insert(args.end(), {"--workers", std::to_string(workers)});
    const auto r = test::run_ecosim(args);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_THAT(r.err, HasSubstr("campaign 'c' (1): 4 cells x 3 episodes, 6 episodes to run"));
    EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 2);
    EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), 6);
    EXPECT_EQ(count_rows(db, "SELECT count(*) FROM cell_metrics WHERE episodes = 3"), 4);
    EXPECT_EQ(run_of(db, "c", "level0", 8), run_of(db, "same", "level0", 8));
    EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs WHERE finished_at IS NULL"), 0);
    EXPECT_EQ(count_rows(db, "SELECT count(*) FROM campaigns WHERE finished_at IS NULL"), 0);
  }
  // A rerun adds nothing and does not fail either.
  const auto r = test::run_ecosim(eval_args(campaign, db));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), 6);
}

}  // namespace
}  // namespace ecosim
