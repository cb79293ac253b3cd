#include "training/training_config.hpp"

#include "support/error_matchers.hpp"
#include "support/scenario_builder.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

const std::string kMinimal =
    "scenario: s.sumocfg\nrecord: {out: x.db}\n"
    "training: {name: n, observations: 13, policy: p.policy}\n";

TEST(TrainingConfig, ShippedTrainingFilesReadBackToThemselves) {
  test::TempDir dir;
  const auto policies =
      test::shipped_scenario().parent_path().parent_path().parent_path() / "policies";
  for (const char* name : {"level1", "level2", "av_with_e", "av_without_e"}) {
    const std::string text = resolved_training_yaml(
        load_training_config(policies / (std::string(name) + ".train.yaml")));
    const auto again = load_training_config(dir.write(std::string(name) + ".yaml", text));
    EXPECT_EQ(resolved_training_yaml(again), text) << name;
  }
}

TEST(TrainingConfig, DefaultsOfTheTrainingSection) {
  test::TempDir dir;
  const auto c = load_training_config(dir.write("t.yaml", kMinimal));
  EXPECT_EQ(c.min_visits, 20);
  EXPECT_EQ(c.block_episodes, 500);
  EXPECT_EQ(c.checkpoint, dir.path() / "p.policy.checkpoint");
  EXPECT_DOUBLE_EQ(c.learner.epsilon, 0.01);
  EXPECT_EQ(c.experiment.file, dir.path() / "t.yaml");
}

TEST(TrainingConfig, ErrorsNameTheKey) {
  test::TempDir dir;
  const auto fails = [&](const std::string& text, const std::string& message) {
    EXPECT_THROW_MSG(load_training_config(dir.write("x.yaml", text)), InputError,
                     HasSubstr(message));
  };
  fails("scenario: s.sumocfg\n", "training: expected a map, found no such key");
  fails(kMinimal + "extra: 1\n", "extra: expected one of the keys scenario, seed, episodes");
  fails("training: {name: n, observations: 13, policy: p, lerner: {}}\n",
        "training.lerner: expected one of the keys name, observations, min_visits, "
        "block_episodes, checkpoint_episodes, policy, checkpoint, learner, found unknown key");
  fails("training: {observations: 13, policy: p}\n",
        "training.name: expected a string, found no such key");
  fails("training: {name: n, observations: 12, policy: p}\n",
        "training.observations: expected 11 or 13, found 12");
  fails("training: {name: n, observations: 13, policy: p, checkpoint_episodes: 700}\n",
        "training.checkpoint_episodes: expected a multiple of block_episodes (500), found 700");
  fails("training: {name: n, observations: 13, policy: p, min_visits: -1}\n",
        "training.min_visits: expected a whole number in [0, 1000000000], found -1");
  fails("training: {name: n, observations: 13, policy: p, learner: {gamma0: 2}}\n",
        "training.learner.gamma0: expected a number in [0, 1], found 2");
  fails("training: {name: n, observations: 13, policy: p}\n",
        "scenario: expected the .sumocfg of the training scenario, found no such key");
  fails("scenario: s.sumocfg\ntraining: {name: n, observations: 13, policy: p}\n",
        "record: expected record.out, the database for the learning curves, found none");
}

}  // namespace
}  // namespace ecosim
