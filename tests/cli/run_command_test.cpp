// `ecosim run` end to end on the shipped scenario with real SUMO, then checks on the database.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "config/vehicle_file.hpp"
#include "results/sqlite_db.hpp"
#include "support/cli_runner.hpp"
#include "support/db_dump.hpp"
#include "support/error_matchers.hpp"
#include "support/kill_run.hpp"
#include "support/scenario_builder.hpp"
#include "support/temp_dir.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {
using test::count_rows;
using test::dump_table;
using ::testing::HasSubstr;

std::vector<std::string> run_args(const std::filesystem::path& db, int episodes, int seed = 1) {
  return {"run",
          test::shipped_scenario().string(),
          "--config",
          test::level0_experiment().string(),
          "--episodes",
          std::to_string(episodes),
          "--episode-steps",
          "40",
          "--seed",
          std::to_string(seed),
          "--out",
          db.string(),
          "--quiet"};
}

// The tables every run writes, as before the fleet's energy (issue 23).
std::string episode_tables(const std::filesystem::path& db) {
  return dump_table(db, "episodes", "episode") +
         dump_table(db, "vehicle_steps", "episode, step, vehicle") +
         dump_table(db, "ego_steps", "episode, step") +
         dump_table(db, "collisions", "episode, step, vehicle_a, vehicle_b");
}

std::string all_tables(const std::filesystem::path& db) {
  return episode_tables(db) + dump_table(db, "fleet_energy", "episode, fleet") +
         dump_table(db, "fleet_cars", "episode, vehicle");
}

TEST(RunCommand, EndToEndOnTheShippedScenario) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  auto args = run_args(db, 3);
  args.pop_back();  // with progress and summary
  const auto r = test::run_ecosim(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("collision rate"));
  EXPECT_THAT(r.out, HasSubstr("MPGe w/o collision"));
  EXPECT_THAT(r.out, HasSubstr("results: " + db.string() + " (run 1)"));
  EXPECT_THAT(r.err, HasSubstr("episodes: 3/3"));

  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM runs WHERE kind = 'run' AND sumo_version LIKE "
                       "'SUMO 1.15%' AND seed = 1 AND finished_at IS NOT NULL AND "
                       "config_text LIKE '%episodes: 3%' AND git_revision <> ''"),
            1);
  // The experiment file, the scenario (sumocfg, net, routes), the vehicle and its four maps.
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM run_files"), 1 + 3 + 5);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), 3);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM episodes WHERE cars = 25 AND steps_recorded = 1 "
                       "AND soc_start_pct BETWEEN 15 AND 90 AND distance_m > 0 AND mpge > 0"),
            3);
  // Each episode: every vehicle at the start, the ego at every step it took.
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM vehicle_steps WHERE step = 0"), 3 * 26);
  EXPECT_EQ(count_rows(db, "SELECT sum(steps) FROM episodes"),
            count_rows(db, "SELECT count(*) FROM ego_steps"));
  // Level-0 traffic and ego: nobody changes lane, no speed ever rises.
  EXPECT_EQ(count_rows(db, "SELECT sum(lane_changes_total) FROM episodes"), 0);
  EXPECT_EQ(
      count_rows(db,
                 "SELECT count(*) FROM vehicle_steps a JOIN vehicle_steps b ON "
                 "a.run_id = b.run_id AND a.episode = b.episode AND a.vehicle = b.vehicle "
                 "AND b.step = a.step + 1 WHERE b.speed_mps > a.speed_mps OR b.lane <> a.lane"),
      0);
  // The ego's stored trace adds up to the episode summary.
  EXPECT_EQ(
      count_rows(db,
                 "SELECT count(*) FROM episodes e WHERE abs(e.reward_r - (SELECT sum(reward_r) "
                 "FROM ego_steps s WHERE s.episode = e.episode)) > 1e-6"),
      0);
}

// The summary's last column averages MPGe over the episodes without an ego collision only.
TEST(RunCommand, SummaryShowsMpgeOverCollisionFreeEpisodes) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  auto args = run_args(db, 12);
  args.pop_back();  // with the summary
  args.insert(args.end(), {"--ego-policy", "random"});
  // Episodes of 40 s, so that a random ego both collides (after its MPGe is defined) and survives
  // among them on the calibrated 2100 m ring.
  const auto r = test::run_ecosim(args);
  ASSERT_EQ(r.code, 0) << r.err;

  auto rdb = SqliteDb::open_read_only(db);
  SqliteStatement q(rdb,
                    "SELECT count(collision_step), count(*) - count(collision_step), "
                    "avg(mpge), avg(CASE WHEN collision_step IS NULL THEN mpge END) FROM episodes");
  ASSERT_TRUE(q.step());
  // Both kinds of episode occur, so the two averages differ and the column means something.
  ASSERT_GT(q.column_int(0), 0);
  ASSERT_GT(q.column_int(1), 0);
  char all[32], clean[32];
  std::snprintf(all, sizeof all, "%.1f", q.column_double(2));
  std::snprintf(clean, sizeof clean, "%.1f", q.column_double(3));
  ASSERT_STRNE(all, clean);
  EXPECT_THAT(r.out, HasSubstr(std::string(" ") + all + " "));
  EXPECT_THAT(r.out, ::testing::ContainsRegex(std::string(" m/s +") + clean + "\n"));
}

TEST(RunCommand, EgoStepsRecordTheObservationItsSourceAndTheActionsProbability) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  // The shipped level-1 policy as the ego: it has rows for some observations, level-0 elsewhere.
  const auto policy = test::shipped_scenario().parent_path().parent_path().parent_path() /
                      "policies" / "level1.policy";
  auto args = run_args(db, 4);
  args.insert(args.end() - 1, {"--ego-policy", policy.string()});
  ASSERT_EQ(test::run_ecosim(args).code, 0);
  const auto steps = count_rows(db, "SELECT count(*) FROM ego_steps");
  ASSERT_GT(steps, 0);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM ego_steps WHERE observation BETWEEN 0 AND 177146 AND "
                       "policy_source IN ('kept', 'fallback') AND action_probability > 0 AND "
                       "action_probability <= 1"),
            steps);
  EXPECT_GT(count_rows(db, "SELECT count(*) FROM ego_steps WHERE policy_source = 'kept'"), 0);
  // Level-0 (the fallback) is deterministic.
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM ego_steps WHERE policy_source = 'fallback' AND "
                       "action_probability <> 1"),
            0);
  // The FSM has no observation, source or probability.
  args = run_args(db, 1);
  args.insert(args.end() - 1, {"--ego-policy", "fsm"});
  ASSERT_EQ(test::run_ecosim(args).code, 0);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM ego_steps s JOIN episodes e USING (run_id, episode) "
                       "WHERE e.policy = 'fsm' AND (s.observation IS NOT NULL OR s.policy_source "
                       "IS NOT NULL OR s.action_probability IS NOT NULL)"),
            0);
  // Its trace (fsm_steps): one row per FSM step, none for other egos, and its modes are the
  // episodes' mode counts.
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM fsm_steps f JOIN episodes e USING (run_id, episode) "
                       "WHERE e.policy = 'fsm'"),
            count_rows(db,
                       "SELECT count(*) FROM ego_steps s JOIN episodes e USING (run_id, episode) "
                       "WHERE e.policy = 'fsm'"));
  EXPECT_GT(count_rows(db, "SELECT count(*) FROM fsm_steps"), 0);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM fsm_steps f JOIN episodes e USING (run_id, episode) "
                       "WHERE e.policy <> 'fsm'"),
            0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM fsm_steps WHERE mode = 'A'"),
            count_rows(db, "SELECT sum(fsm_steps_a) FROM episodes WHERE policy = 'fsm'"));
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM fsm_steps WHERE mode = 'C'"),
            count_rows(db, "SELECT sum(fsm_steps_c) FROM episodes WHERE policy = 'fsm'"));
}

TEST(RunCommand, RerunAddsNothingAndMoreEpisodesContinueTheRun) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  ASSERT_EQ(test::run_ecosim(run_args(db, 2)).code, 0);
  const std::string first = all_tables(db);
  ASSERT_EQ(test::run_ecosim(run_args(db, 2)).code, 0);
  EXPECT_EQ(all_tables(db), first);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 1);
  ASSERT_EQ(test::run_ecosim(run_args(db, 3)).code, 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 1);
  // The run's claim is gone with it: no lock file is left beside the database (issue 33).
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".lock-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), 3);
  // The first two episodes are untouched, and the third equals a fresh three-episode run's.
  const auto fresh = dir.path() / "fresh.db";
  ASSERT_EQ(test::run_ecosim(run_args(fresh, 3)).code, 0);
  EXPECT_EQ(all_tables(db), all_tables(fresh));
}

TEST(RunCommand, SameSeedGivesIdenticalTablesAndAnotherSeedDiffers) {
  test::TempDir dir;
  ASSERT_EQ(test::run_ecosim(run_args(dir.path() / "a.db", 3, 5)).code, 0);
  ASSERT_EQ(test::run_ecosim(run_args(dir.path() / "b.db", 3, 5)).code, 0);
  ASSERT_EQ(test::run_ecosim(run_args(dir.path() / "c.db", 3, 6)).code, 0);
  const auto a = all_tables(dir.path() / "a.db");
  EXPECT_EQ(a, all_tables(dir.path() / "b.db"));
  EXPECT_NE(dump_table(dir.path() / "a.db", "vehicle_steps", "episode, step, vehicle"),
            dump_table(dir.path() / "c.db", "vehicle_steps", "episode, step, vehicle"));
}

// Counting the fleet's energy changes no episode: with fleet.energy off every other table is the
// same and the fleet's are empty; a level's own vehicle file is one of the run's inputs.
TEST(RunCommand, TheFleetsEnergyChangesNoEpisode) {
  test::TempDir dir;
  ASSERT_EQ(test::run_ecosim(run_args(dir.path() / "on.db", 3, 5)).code, 0);
  auto off = run_args(dir.path() / "off.db", 3, 5);
  off.insert(off.end(), {"--set", "fleet.energy=off"});
  ASSERT_EQ(test::run_ecosim(off).code, 0);
  // The one column that differs: the cars' energy balance is counted with their energy (0 here),
  // NULL without it.
  EXPECT_EQ(test::count_rows(dir.path() / "on.db",
                             "SELECT count(*) FROM episodes WHERE cars_balance_violations = 0"),
            3);
  EXPECT_EQ(test::count_rows(dir.path() / "off.db",
                             "SELECT count(*) FROM episodes WHERE cars_balance_violations IS NULL"),
            3);
  {
    auto on = SqliteDb::open_for_writing(dir.path() / "on.db");
    on.exec("UPDATE episodes SET cars_balance_violations = NULL");
  }
  EXPECT_EQ(episode_tables(dir.path() / "on.db"), episode_tables(dir.path() / "off.db"));
  EXPECT_EQ(test::count_rows(dir.path() / "on.db",
                             "SELECT count(*) FROM fleet_energy WHERE fleet = 'all'"),
            3);
  EXPECT_EQ(test::count_rows(dir.path() / "on.db", "SELECT count(*) FROM fleet_cars"),
            test::count_rows(dir.path() / "on.db", "SELECT sum(cars) FROM episodes"));
  EXPECT_EQ(test::count_rows(dir.path() / "off.db", "SELECT count(*) FROM fleet_energy"), 0);
  EXPECT_EQ(test::count_rows(dir.path() / "off.db", "SELECT count(*) FROM fleet_cars"), 0);
  // The default is left out of the resolved configuration (older runs keep their identity).
  EXPECT_EQ(test::count_rows(dir.path() / "on.db",
                             "SELECT count(*) FROM runs WHERE config_text LIKE '%fleet%'"),
            0);
  EXPECT_EQ(
      test::count_rows(dir.path() / "off.db",
                       "SELECT count(*) FROM runs WHERE config_text LIKE '%fleet:%energy: off%'"),
      1);

  auto own = run_args(dir.path() / "own.db", 1, 5);
  own.insert(own.end(), {"--set", "fleet.vehicles.level1=" + default_vehicle_path().string()});
  ASSERT_EQ(test::run_ecosim(own).code, 0);
  EXPECT_EQ(test::count_rows(dir.path() / "own.db",
                             "SELECT count(*) FROM run_files WHERE role = 'fleet.level1:vehicle'"),
            1);

  auto missing = run_args(dir.path() / "missing.db", 1, 5);
  missing.insert(missing.end(),
                 {"--set", "fleet.vehicles.level2=" + (dir.path() / "no.yaml").string()});
  const auto r = test::run_ecosim(missing);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err,
              ::testing::HasSubstr("fleet.vehicles.level2: " + (dir.path() / "no.yaml").string()));
}

TEST(RunCommand, WorkersAndShardsGiveTheSameTables) {
  test::TempDir dir;
  ASSERT_EQ(test::run_ecosim(run_args(dir.path() / "one.db", 5)).code, 0);
  auto two = run_args(dir.path() / "two.db", 5);
  two.insert(two.end(), {"--workers", "2"});
  ASSERT_EQ(test::run_ecosim(two).code, 0);
  EXPECT_EQ(all_tables(dir.path() / "one.db"), all_tables(dir.path() / "two.db"));
  // Two "machines" writing shards into one database.
  for (const char* shard : {"1/2", "0/2"}) {
    auto a = run_args(dir.path() / "shards.db", 5);
    a.insert(a.end(), {"--shard", shard});
    ASSERT_EQ(test::run_ecosim(a).code, 0);
  }
  EXPECT_EQ(all_tables(dir.path() / "one.db"), all_tables(dir.path() / "shards.db"));
}

// Running `args` again (into `db`) ends with the tables of an uninterrupted run of `episodes`.
void expect_resumes_to_a_fresh_run(const test::TempDir& dir, const std::vector<std::string>& args,
                                   const std::filesystem::path& db, int episodes) {
  ASSERT_EQ(test::run_ecosim(args).code, 0);
  const auto fresh = dir.path() / "fresh.db";
  ASSERT_EQ(test::run_ecosim(run_args(fresh, episodes)).code, 0);
  EXPECT_EQ(all_tables(db), all_tables(fresh));
}

TEST(RunCommand, AKilledRunLeavesWholeEpisodesAndResumesToTheSameResult) {
  test::TempDir dir;
  const auto db = dir.path() / "killed.db";
  auto args = run_args(db, 40);
  test::kill_once_episodes_stored(args, db, 3);
  const long long stored = count_rows(db, "SELECT count(*) FROM episodes");
  ASSERT_GE(stored, 3);
  // Every stored episode is complete.
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM episodes e WHERE steps <> (SELECT count(*) FROM "
                       "ego_steps s WHERE s.episode = e.episode) OR cars + 1 <> (SELECT count(*) "
                       "FROM vehicle_steps v WHERE v.episode = e.episode AND v.step = 0)"),
            0);
  expect_resumes_to_a_fresh_run(dir, args, db, 40);
}

// SIGTERM to the parent alone stops a run with workers like Ctrl-C: whole episodes, exit 130, and
// the same command finishes it (issue 12: SIGTERM should behave like SIGINT).
TEST(RunCommand, SigtermStopsAfterWholeEpisodesAndResumes) {
  test::TempDir dir;
  const auto db = dir.path() / "stopped.db";
  auto args = run_args(db, 60);
  args.insert(args.end(), {"--workers", "2"});
  const int status = test::signal_once_rows_stored(args, db, "episodes", 2, SIGTERM);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_LT(count_rows(db, "SELECT count(*) FROM episodes"), 60);
  expect_resumes_to_a_fresh_run(dir, args, db, 60);
}

// Two processes on one run: the second says so before working (issue 12: it did all its work,
// then died with a raw UNIQUE-constraint error).
TEST(RunCommand, ASecondWriterOfTheSameRunIsRefusedBeforeWorking) {
  test::TempDir dir;
  const auto db = dir.path() / "shared.db";
  const auto args = run_args(db, 60);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) _exit(test::run_ecosim_plain(args));
  test::wait_for_rows(db, "episodes", 1);
  const auto second = test::run_ecosim(args);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(second.code, 2);
  EXPECT_THAT(second.err, HasSubstr("run 1 is being written by another ecosim process (pid"));
  expect_resumes_to_a_fresh_run(dir, args, db, 60);  // adds nothing: it was complete
}

// The run's identity does not depend on how the paths are spelled (issue 12: relative, absolute
// and "from another directory" made three runs and repeated the work).
TEST(RunCommand, OneRunWhateverThePathsSpelling) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  const auto scenario = test::shipped_scenario();
  const auto config = test::level0_experiment();
  const std::filesystem::path winding =
      scenario.parent_path() / ".." / scenario.parent_path().filename() / "." / "scenario.sumocfg";
  std::filesystem::create_directory_symlink(config.parent_path(), dir.path() / "link");
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(scenario.parent_path());
  auto args = run_args(db, 1);
  args[1] = "scenario.sumocfg";  // relative to the working directory
  EXPECT_EQ(test::run_ecosim(args).code, 0);
  std::filesystem::current_path(here);
  args = run_args(db, 2);
  args[1] = winding.string();
  args[3] = (dir.path() / "link" / config.filename()).string();  // through a symbolic link
  EXPECT_EQ(test::run_ecosim(args).code, 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 1);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes"), 2);
}

// Issue 19 C: with the network named in single quotes (or by SUMO's synonym `net`) the network
// was left out of the run's identity, so a changed network continued the old run.
TEST(RunCommand, AChangedNetworkIsAnotherRunHoweverTheConfigurationNamesIt) {
  for (const std::string element :
       {"<net-file value='ring.net.xml'/>", "<net value=\"ring.net.xml\"/>"}) {
    SCOPED_TRACE(element);
    test::TempDir dir;
    const auto src = test::shipped_scenario().parent_path();
    for (const char* f : {"ring.net.xml", "vehicles.rou.xml"}) {
      std::filesystem::copy_file(src / f, dir.path() / f);
    }
    std::string cfg = read_text_file(src / "scenario.sumocfg");
    cfg.replace(cfg.find("<net-file value=\"ring.net.xml\"/>"), 32, element);
    const auto scenario = dir.write("scenario.sumocfg", cfg);
    const auto db = dir.path() / "r.db";
    auto args = run_args(db, 1);
    args[1] = scenario.string();
    ASSERT_EQ(test::run_ecosim(args).code, 0);
    std::string net = read_text_file(dir.path() / "ring.net.xml");
    for (std::size_t p = net.find("length=\"525.00\""); p != std::string::npos;
         p = net.find("length=\"525.00\"", p)) {
      net.replace(p, 15, "length=\"500.00\"");
    }
    dir.write("ring.net.xml", net);
    args = run_args(db, 2);
    args[1] = scenario.string();
    ASSERT_EQ(test::run_ecosim(args).code, 0);
    EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 2);
    EXPECT_EQ(count_rows(db, "SELECT count(*) FROM run_files WHERE path LIKE '%ring.net.xml'"), 2);
  }
}

// Routes are as long as the longest episode drives (issue 12: 1,200 steps failed half-way with
// "Vehicle 'car0' is not known").
TEST(RunCommand, LongEpisodesRunToTheirEnd) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  auto args = run_args(db, 1);
  args[7] = "1200";
  args.insert(args.end(), {"--cars", "5", "--record", "none"});
  const auto r = test::run_ecosim(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes WHERE steps = 1200"), 1);
}

TEST(RunCommand, ANetworkThatIsNotAThreeLaneRingExitsWithTwo) {
  test::TempDir dir;
  const auto cfg = test::build_straight_scenario(dir);
  dir.write("experiment.yaml", "episodes: 1\nrecord: {out: r.db}\n");
  const auto r = test::run_ecosim({"run", cfg.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("expected one closed ring of 3-lane edges, found lane 'hw_0'"));
}

TEST(RunCommand, MissingOrBadExperimentConfigurationExitsWithTwo) {
  test::TempDir dir;
  const auto cfg = test::build_ring_scenario(dir, 3);
  auto r = test::run_ecosim({"run", cfg.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("experiment.yaml: no experiment configuration beside"));
  const auto bad = dir.write("bad.yaml", "episodes: 2\ntraffic:\n  cars: many\n");
  r = test::run_ecosim({"run", cfg.string(), "--config", bad.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:3:9: traffic.cars: expected a number or a range"));
  r = test::run_ecosim({"run", cfg.string(), "--config", bad.string(), "--cars", "x"});
  EXPECT_EQ(r.code, 2);
}

// Issue 21: --config may name a training file, run as the experiment it holds: the same episodes
// and the same run as the experiment file without the training section (which is checked, not
// used: nothing is trained, no policy written).
TEST(RunCommand, ATrainingFileRunsAsTheExperimentItHolds) {
  test::TempDir dir;
  const std::string experiment =
      "traffic:\n  policies: {level0: level0, level1: level0, level2: level0}\n";
  const std::string world = experiment + "scenario: " + test::shipped_scenario().string() +
                            "\nrecord: {steps: none, out: curves.db}\n";
  const auto e = dir.write("e.yaml", experiment);
  const auto t = dir.write("t.train.yaml",
                           world + "training: {name: t, observations: 11, policy: t.policy}\n");
  const auto args = [&](const std::filesystem::path& config, const std::filesystem::path& db) {
    return std::vector<std::string>{"run",
                                    test::shipped_scenario().string(),
                                    "--config",
                                    config.string(),
                                    "--episodes",
                                    "2",
                                    "--episode-steps",
                                    "40",
                                    "--seed",
                                    "7",
                                    "--record",
                                    "none",
                                    "--out",
                                    db.string(),
                                    "--quiet"};
  };
  const auto a = dir.path() / "a.db", b = dir.path() / "b.db";
  ASSERT_EQ(test::run_ecosim(args(e, a)).code, 0);
  const auto r = test::run_ecosim(args(t, b));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(dump_table(b, "episodes", "episode"), dump_table(a, "episodes", "episode"));
  ASSERT_EQ(test::run_ecosim(args(t, a)).code, 0);
  EXPECT_EQ(count_rows(a, "SELECT count(*) FROM runs"), 1);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "t.policy"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "curves.db"));
  const auto bad = dir.write("bad.train.yaml",
                             world + "training: {name: t, observations: 12, policy: t.policy}\n");
  const auto refused = test::run_ecosim(args(bad, dir.path() / "c.db"));
  EXPECT_EQ(refused.code, 2);
  EXPECT_THAT(refused.err, HasSubstr("training.observations: expected 11 or 13"));
}

// Issue 20: the safety add-on is part of a run's identity; off (the default, or --addon none) the
// run is the one without it, which adds nothing when run again.
TEST(RunCommand, TheAddOnIsARunOfItsOwnAndOffIsTheRunWithoutIt) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  auto args = run_args(db, 3);
  args.insert(args.end(), {"--ego-policy", "random", "--cars", "20"});
  ASSERT_EQ(test::run_ecosim(args).code, 0);
  const std::string plain = all_tables(db);
  auto off = args;
  off.insert(off.end(), {"--addon", "none"});
  ASSERT_EQ(test::run_ecosim(off).code, 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 1);
  EXPECT_EQ(all_tables(db), plain);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs WHERE config_text LIKE '%addon%'"), 0);
  auto on = args;
  on.insert(on.end(), {"--addon", "return_to_lane"});
  ASSERT_EQ(test::run_ecosim(on).code, 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 2);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM runs WHERE config_text LIKE '%addon: "
                       "return_to_lane%' AND config_text LIKE '%front_range_m: 100%'"),
            1);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM episodes WHERE ego_addon_aborts IS NULL"), 0);
  auto bad = args;
  bad.insert(bad.end(), {"--addon", "sometimes"});
  EXPECT_EQ(test::run_ecosim(bad).code, 2);
}

TEST(RunCommand, HelpDocumentsEveryOption) {
  const auto r = test::run_ecosim({"run", "--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* o :
       {"SCENARIO", "--config", "--episodes", "--seed", "--out", "--cars", "--episode-steps",
        "--record", "--ego-policy", "--addon", "--workers", "--shard", "--quiet"}) {
    EXPECT_THAT(r.out, HasSubstr(o));
  }
}

}  // namespace
}  // namespace ecosim
