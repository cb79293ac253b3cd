// The training loop (Algorithm 1 as a job) without SUMO: FakeTraffic. The command's tests, with
// real SUMO, are in tests/cli/train_command_test.cpp.
#include "training/trainer.hpp"

#include <gtest/gtest.h>

#include "support/db_dump.hpp"
#include "support/level1_training.hpp"
#include "support/temp_dir.hpp"
#include "traffic/fake_traffic.hpp"

namespace ecosim {
namespace {

using test::expect_same_training;
using test::level1_config;

// The training loop without SUMO: the plan is made as for `ecosim train`, the traffic is the
// in-memory fake, and the fake is made only when there is work.
struct FakeTraining {
  TrainingConfig config;
  Plan plan;
  int traffics_made = 0;
  FakeTraining(const std::filesystem::path& cfg, int episodes) {
    config = load_training_config(cfg);
    ConfigOverrides o;
    o.episodes = episodes;
    plan = make_training_plan(config, o, "test", std::nullopt);
  }
  TrainingSummary run() {
    TrainingOptions opt;
    opt.make_traffic = [this](const TrafficRequest&) -> std::unique_ptr<Traffic> {
      ++traffics_made;
      return std::make_unique<FakeTraffic>(make_test_ring(1000, 3), 5.0);
    };
    return train(plan, config, opt);
  }
};

TEST(Trainer, TrainsOnFakeTrafficDeterministicallyAndResumesToTheSameResult) {
  test::TempDir a, b;
  FakeTraining straight(level1_config(a, 40, 10, 20), 40);
  const TrainingSummary s = straight.run();
  EXPECT_EQ(s.episodes_this_call, 40);
  EXPECT_GT(s.states_visited, 10u);
  EXPECT_EQ(straight.traffics_made, 1);
  EXPECT_EQ(test::count_rows(a.path() / "curves.db", "SELECT count(*) FROM training_blocks"), 4);

  const auto cfg_b = level1_config(b, 40, 10, 20);
  FakeTraining first(cfg_b, 20);
  first.run();
  FakeTraining rest(cfg_b, 40);
  const TrainingSummary r = rest.run();
  EXPECT_TRUE(r.resumed);
  EXPECT_EQ(r.episodes_this_call, 20);
  EXPECT_EQ(r.steps, s.steps);
  EXPECT_EQ(r.average_reward, s.average_reward);
  expect_same_training(a, b);
  // Finished: no traffic is made, nothing is trained again.
  FakeTraining again(cfg_b, 40);
  EXPECT_EQ(again.run().episodes_this_call, 0);
  EXPECT_EQ(again.traffics_made, 0);
}

}  // namespace
}  // namespace ecosim
