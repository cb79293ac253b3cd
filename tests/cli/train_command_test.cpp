// `ecosim train`: short trainings on the shipped scenario with real SUMO, resumed, interrupted,
// refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "policy/policy_file.hpp"
#include "results/sqlite_db.hpp"
#include "support/cli_runner.hpp"
#include "support/db_dump.hpp"
#include "support/kill_run.hpp"
#include "support/level1_training.hpp"
#include "support/scenario_builder.hpp"
#include "support/temp_dir.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {

using test::expect_same_training;
using test::level1_config;

double mean_reward(const std::filesystem::path& db, const std::string& policy_like) {
  SqliteDb con = SqliteDb::open_read_only(db);
  SqliteStatement q(con,
                    "SELECT avg(reward_r / steps) FROM episodes e JOIN runs r USING (run_id) "
                    "WHERE r.config_text LIKE ?1");
  q.bind(1, "%policy: " + policy_like + "%");
  return q.step() ? q.column_double(0) : 0.0;
}

TEST(Trainer, BriefLevelOneTrainingBeatsUniformRandomOnTheSameSeeds) {
  test::TempDir dir;
  const auto cfg = level1_config(dir, 400);
  ASSERT_EQ(test::run_ecosim({"train", cfg.string(), "--quiet"}).code, 0);
  const auto policy = dir.path() / "level1.policy";
  ASSERT_TRUE(std::filesystem::exists(policy));
  EXPECT_GT(read_policy_file(policy).states.size(), 10u);
  // Evaluate both on 40 episodes of the same seeds against level-0 traffic.
  const auto eval = dir.path() / "eval.db";
  for (const std::string& p : {policy.string(), std::string("random")}) {
    ASSERT_EQ(test::run_ecosim({"run", test::shipped_scenario().string(), "--config",
                                test::level0_experiment().string(), "--episodes", "40",
                                "--episode-steps", "100", "--seed", "77", "--record", "none",
                                "--ego-policy", p, "--out", eval.string(), "--quiet"})
                  .code,
              0);
  }
  const double trained = mean_reward(eval, policy.string());
  const double random = mean_reward(eval, "random");
  EXPECT_GT(trained, random) << "trained " << trained << " random " << random;
  // The learning curve was stored, one row per block of 50 episodes.
  EXPECT_EQ(test::count_rows(dir.path() / "curves.db", "SELECT count(*) FROM training_blocks"), 8);
}

TEST(Trainer, AResumedTrainingEqualsAnUninterruptedOne) {
  test::TempDir a, b;
  // Uninterrupted: 60 episodes.
  ASSERT_EQ(test::run_ecosim({"train", level1_config(a, 60, 10, 20).string(), "--quiet"}).code, 0);
  // Interrupted after the checkpoint at 40 episodes, then resumed with the same command.
  const auto cfg_b = level1_config(b, 60, 10, 20);
  ASSERT_EQ(test::run_ecosim({"train", cfg_b.string(), "--episodes", "40", "--quiet"}).code, 0);
  const auto resumed = test::run_ecosim({"train", cfg_b.string()});
  ASSERT_EQ(resumed.code, 0);
  EXPECT_NE(resumed.out.find("20 in this call, resumed from the checkpoint"), std::string::npos)
      << resumed.out;
  expect_same_training(a, b);
  // Running the finished training again changes nothing.
  const auto states = read_policy_file(b.path() / "level1.policy").states.size();
  ASSERT_EQ(test::run_ecosim({"train", cfg_b.string(), "--quiet"}).code, 0);
  EXPECT_EQ(read_policy_file(b.path() / "level1.policy").states.size(), states);
}

// SIGTERM (as Ctrl-C) stops a training at the end of its learning-curve block with a checkpoint
// there and exit code 130; the same command then finishes it to the uninterrupted result (issue
// 12: train had no signal handling and lost up to 999 episodes).
TEST(Trainer, SigtermCheckpointsAtTheBlockAndResumesToTheSameResult) {
  test::TempDir a, b;
  ASSERT_EQ(test::run_ecosim({"train", level1_config(a, 200, 10, 1000).string(), "--quiet"}).code,
            0);
  const auto cfg_b = level1_config(b, 200, 10, 1000);
  const auto curves = b.path() / "curves.db";
  // Once the first block is stored the handler is installed; then signal.
  const int status = test::signal_once_rows_stored({"train", cfg_b.string(), "--quiet"}, curves,
                                                   "training_blocks", 1, SIGTERM);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(std::filesystem::exists(b.path() / "level1.policy.checkpoint"));
  EXPECT_FALSE(std::filesystem::exists(b.path() / "level1.policy"));
  const long long blocks = test::count_rows(curves, "SELECT count(*) FROM training_blocks");
  EXPECT_LT(blocks, 20) << "finished before the signal: the test proves nothing";
  const auto resumed = test::run_ecosim({"train", cfg_b.string()});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resumed from the checkpoint"), std::string::npos) << resumed.out;
  expect_same_training(a, b);
}

// A second process on the same training is refused before it works (it would race the first
// for the checkpoint and the policy file).
TEST(Trainer, ASecondTrainingOfTheSameRunIsRefused) {
  test::TempDir dir;
  const auto cfg = level1_config(dir, 200, 10, 1000);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) _exit(test::run_ecosim_plain({"train", cfg.string(), "--quiet"}));
  test::wait_for_rows(dir.path() / "curves.db", "training_blocks", 1);
  const auto second = test::run_ecosim({"train", cfg.string(), "--quiet"});
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(second.code, 2);
  EXPECT_NE(second.err.find("is being written by another ecosim process"), std::string::npos)
      << second.err;
}

TEST(Trainer, ACheckpointOfAnotherConfigurationIsRefused) {
  test::TempDir dir;
  const auto cfg = level1_config(dir, 20, 10, 10);
  ASSERT_EQ(test::run_ecosim({"train", cfg.string(), "--quiet"}).code, 0);
  std::string text = read_text_file(cfg);
  text.replace(text.find("seed: 11"), 8, "seed: 12");
  dir.write("level1.train.yaml", text);
  const auto r = test::run_ecosim({"train", cfg.string(), "--quiet"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("made by another training configuration"), std::string::npos) << r.err;
  EXPECT_EQ(test::run_ecosim({"train", cfg.string(), "--quiet", "--restart"}).code, 0);
}

}  // namespace
}  // namespace ecosim
