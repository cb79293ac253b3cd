// `ecosim merge` end to end: the shard databases of `run` and `eval` joined into the tables one
// process writes, and the inputs it refuses (leaving the output as it was).
#include <gtest/gtest.h>

#include <algorithm>

#include "results/sqlite_db.hpp"
#include "support/cli_runner.hpp"
#include "support/db_dump.hpp"
#include "support/error_matchers.hpp"
#include "support/scenario_builder.hpp"
#include "support/temp_dir.hpp"

namespace ecosim {
namespace {
using test::count_rows;
using test::dump_table;
using ::testing::HasSubstr;

std::vector<std::string> run_args(const std::filesystem::path& db, const std::string& shard,
                                  int seed = 1) {
  std::vector<std::string> a = {"run",
                                test::shipped_scenario().string(),
                                "--config",
                                test::level0_experiment().string(),
                                "--episodes",
                                "6",
                                "--episode-steps",
                                "30",
                                "--seed",
                                std::to_string(seed),
                                "--ego-policy",
                                "random",
                                "--out",
                                db.string(),
                                "--quiet"};
  if (!shard.empty()) a.insert(a.end(), {"--shard", shard});
  return a;
}

// Every table of a run's episodes, by primary key, without run ids.
std::string episode_tables(const std::filesystem::path& db) {
  return dump_table(db, "episodes", "episode") +
         dump_table(db, "vehicle_steps", "episode, step, vehicle") +
         dump_table(db, "ego_steps", "episode, step") +
         dump_table(db, "collisions", "episode, step, vehicle_a, vehicle_b");
}

TEST(MergeCommand, RunShardsMergeIntoTheTablesOfOneProcess) {
  test::TempDir dir;
  const auto one = dir.path() / "one.db", s0 = dir.path() / "s0.db", s1 = dir.path() / "s1.db";
  const auto merged = dir.path() / "merged.db";
  ASSERT_EQ(test::run_ecosim(run_args(one, "")).code, 0);
  ASSERT_EQ(test::run_ecosim(run_args(s0, "0/2")).code, 0);
  ASSERT_EQ(test::run_ecosim(run_args(s1, "1/2")).code, 0);
  EXPECT_EQ(count_rows(s0, "SELECT count(*) FROM runs WHERE finished_at IS NULL"), 1);
  const auto r = test::run_ecosim({"merge", merged.string(), s0.string(), s1.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("6 episodes; 1 runs added, 1 continued"));
  EXPECT_EQ(episode_tables(merged), episode_tables(one));
  EXPECT_EQ(count_rows(merged, "SELECT count(*) FROM runs"), 1);
  EXPECT_EQ(count_rows(merged, "SELECT count(*) FROM runs WHERE finished_at IS NOT NULL"), 1);
  EXPECT_EQ(dump_table(merged, "run_files", "role"), dump_table(one, "run_files", "role"));
}

TEST(MergeCommand, EvalShardsMergeIntoTheCellMetricsOfOneProcess) {
  test::TempDir dir;
  const auto campaign =
      dir.write("c.yaml", "scenario: " + test::shipped_scenario().string() +
                              "\nexperiment: " + test::level0_experiment().string() +
                              "\nepisodes_per_cell: 4\nepisode_steps: 30\n"
                              "cars: [0, 8]\npolicies: {a: random, b: level0}\n"
                              "environments: {level0: {mix: {level0: 1, "
                              "level1: 0, level2: 0}}}\n"
                              "cells: [{policies: [a, b], environments: "
                              "[level0]}]\n");
  const auto eval = [&](const std::filesystem::path& db, const std::string& shard) {
    std::vector<std::string> a = {"eval", campaign.string(), "--out", db.string(), "--quiet"};
    if (!shard.empty()) a.insert(a.end(), {"--shard", shard});
    return test::run_ecosim(a).code;
  };
  const auto one = dir.path() / "one.db", s0 = dir.path() / "s0.db", s1 = dir.path() / "s1.db";
  const auto merged = dir.path() / "merged.db";
  ASSERT_EQ(eval(one, ""), 0);
  ASSERT_EQ(eval(s0, "0/2"), 0);
  ASSERT_EQ(eval(s1, "1/2"), 0);
  ASSERT_EQ(test::run_ecosim({"merge", merged.string(), s0.string(), s1.string()}).code, 0);
  const std::string metrics = "cell_metrics";
  EXPECT_EQ(dump_table(merged, metrics, "position"), dump_table(one, metrics, "position"));
  EXPECT_EQ(count_rows(merged, "SELECT count(*) FROM campaigns WHERE finished_at IS NOT NULL"), 1);
  EXPECT_EQ(count_rows(merged, "SELECT count(*) FROM campaign_cells"), 4);
  // The merged database continues like one process's: the same campaign runs nothing more.
  ASSERT_EQ(eval(merged, ""), 0);
  EXPECT_EQ(count_rows(merged, "SELECT count(*) FROM episodes"), 16);
}

TEST(MergeCommand, RefusesInputsThatAreNotShardsOfOneCommandAndLeavesTheOutputAlone) {
  test::TempDir dir;
  const auto s0 = dir.path() / "s0.db", s1 = dir.path() / "s1.db", other = dir.path() / "o.db";
  const auto merged = dir.path() / "merged.db";
  ASSERT_EQ(test::run_ecosim(run_args(s0, "0/2")).code, 0);
  ASSERT_EQ(test::run_ecosim(run_args(s1, "1/2")).code, 0);
  ASSERT_EQ(test::run_ecosim(run_args(other, "1/2", /*seed=*/2)).code, 0);
  ASSERT_EQ(test::run_ecosim({"merge", merged.string(), s0.string()}).code, 0);
  const std::string before = episode_tables(merged);

  auto r = test::run_ecosim({"merge", merged.string(), other.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("not shards of one command"));
  r = test::run_ecosim({"merge", merged.string(), s0.string()});  // already in the output
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("episode 0 of a 'run' run with seed 1 is also in"));
  r = test::run_ecosim({"merge", (dir.path() / "x.db").string(), s1.string(), s1.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("the same shard twice?"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.db"));
  r = test::run_ecosim({"merge", s0.string(), s0.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("is the output database too"));
  {  // a training's database is not a shard
    auto db = SqliteDb::open_for_writing(other);
    db.exec("UPDATE runs SET kind = 'train'");
  }
  r = test::run_ecosim({"merge", (dir.path() / "y.db").string(), other.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("is a 'train' run; merge joins the shards of `run` and `eval`"));
  EXPECT_EQ(episode_tables(merged), before);
  // The missing shard completes it.
  ASSERT_EQ(test::run_ecosim({"merge", merged.string(), s1.string()}).code, 0);
  EXPECT_EQ(count_rows(merged, "SELECT count(*) FROM episodes"), 6);
}

// Issue 19: inputs that are not a results database, or that a hand edit broke, are refused by name
// (they gave "write failed" and "map::at"); shards asking for different episodes are refused (the
// merged result depended on the order of the inputs).
TEST(MergeCommand, RefusesBrokenInputsAndShardsThatAskForDifferentEpisodes) {
  test::TempDir dir;
  const auto s0 = dir.path() / "s0.db", s1 = dir.path() / "s1.db";
  const auto merged = dir.path() / "merged.db";
  ASSERT_EQ(test::run_ecosim(run_args(s0, "0/2")).code, 0);
  std::vector<std::string> more = run_args(s1, "1/2");
  more[std::find(more.begin(), more.end(), "--episodes") - more.begin() + 1] = "8";
  ASSERT_EQ(test::run_ecosim(more).code, 0);
  for (const auto& [first, second] : {std::pair{s0, s1}, std::pair{s1, s0}}) {
    const auto r = test::run_ecosim({"merge", merged.string(), first.string(), second.string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr("the shards were made with different --episodes-per-cell or "
                                 "--episodes"));
  }
  EXPECT_FALSE(std::filesystem::exists(merged));

  const auto text = dir.write("t.txt", "not a database\n");
  auto r = test::run_ecosim({"merge", merged.string(), text.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("t.txt: expected a results database (SQLite)"));

  const auto edited = [&](const char* name, const std::string& sql) {
    const auto p = dir.path() / name;
    std::filesystem::copy_file(s0, p);
    auto db = SqliteDb::open_for_writing(p);
    db.exec("PRAGMA foreign_keys = OFF; " + sql);
    return p;
  };
  const auto orphan = edited("orphan.db", "DELETE FROM runs");
  r = test::run_ecosim({"merge", merged.string(), orphan.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("episode 0 belongs to run 1, which is not in its runs table"));
  const std::string cols =
      "kind, run_key, command_line, config_text, ecosim_version, git_revision, seed, started_at";
  const auto twice =
      edited("twice.db", "INSERT INTO runs (" + cols + ") SELECT " + cols + " FROM runs");
  r = test::run_ecosim({"merge", merged.string(), twice.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("runs 1 and 2 have the same identity"));
  EXPECT_FALSE(std::filesystem::exists(merged));
}

// A shard continued with more episodes asks for what it was last asked for: it merges with a shard
// made at that count from the start (review of issue 19).
TEST(MergeCommand, AShardContinuedWithMoreEpisodesMergesWithOneMadeAtThatCount) {
  test::TempDir dir;
  const auto s0 = dir.path() / "s0.db", s1 = dir.path() / "s1.db";
  std::vector<std::string> fewer = run_args(s0, "0/2");
  fewer[std::find(fewer.begin(), fewer.end(), "--episodes") - fewer.begin() + 1] = "4";
  ASSERT_EQ(test::run_ecosim(fewer).code, 0);
  ASSERT_EQ(test::run_ecosim(run_args(s0, "0/2")).code, 0);  // continued to 6
  ASSERT_EQ(test::run_ecosim(run_args(s1, "1/2")).code, 0);
  const auto merged = dir.path() / "m.db";
  const auto r = test::run_ecosim({"merge", merged.string(), s0.string(), s1.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_rows(merged, "SELECT count(*) FROM episodes"), 6);
  EXPECT_EQ(count_rows(merged, "SELECT count(*) FROM runs WHERE finished_at IS NOT NULL"), 1);
}

}  // namespace
}  // namespace ecosim
