#include "experiment/experiment_config.hpp"

#include "support/error_matchers.hpp"
#include "support/scenario_builder.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

TEST(ExperimentConfig, ShippedConfigurationLoads) {
  const auto c = load_experiment_config(test::shipped_scenario().parent_path() / "experiment.yaml");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.episode_steps, 200);
  EXPECT_EQ(c.cars_min, 25);
  EXPECT_DOUBLE_EQ(c.mix[1], 0.55);
  EXPECT_EQ(std::filesystem::path(c.ego_policy).filename(), "av_with_e.policy");  // AV w/ e
  EXPECT_EQ(std::filesystem::path(c.level_policy[1]).filename(), "level1.policy");
  EXPECT_EQ(c.level_policy[0], "level0");
  EXPECT_TRUE(std::filesystem::exists(c.vehicle));
  EXPECT_DOUBLE_EQ(c.kinematics.speed_max_mps, 27.22);
}

TEST(ExperimentConfig, ResolvedYamlReadsBackToItself) {
  test::TempDir dir;
  auto c = load_experiment_config(test::shipped_scenario().parent_path() / "experiment.yaml");
  c.cars_min = 21;
  c.cars_max = 30;
  c.reward.w5 = 0;
  const std::string text = resolved_config_yaml(c);
  const auto again = load_experiment_config(dir.write("r.yaml", text));
  EXPECT_EQ(resolved_config_yaml(again), text);
}

TEST(ExperimentConfig, ErrorsNameTheKey) {
  test::TempDir dir;
  EXPECT_THROW_MSG(load_experiment_config(dir.write("a.yaml", "episodes: 3\nepisode: 2\n")),
                   InputError, HasSubstr("a.yaml:2:1: episode: expected one of the keys"));
  EXPECT_THROW_MSG(load_experiment_config(dir.write(
                       "b.yaml", "traffic:\n  mix: {level0: 0.5, level1: 0.5, level2: 0.5}\n")),
                   InputError, HasSubstr("traffic.mix: expected shares that sum to 1, found 1.5"));
  EXPECT_THROW_MSG(load_experiment_config(dir.write("c.yaml", "traffic: {cars: [30, 21]}\n")),
                   InputError, HasSubstr("traffic.cars: expected a number or a range [lo, hi]"));
  EXPECT_THROW_MSG(load_experiment_config(dir.write("d.yaml", "record: {steps: some}\n")),
                   InputError, HasSubstr("record.steps: expected 'all' or 'none', found 'some'"));
  EXPECT_THROW_MSG(load_experiment_config(dir.write("e.yaml", "kinematics: {speed_min_mps: 30}\n")),
                   InputError,
                   HasSubstr("kinematics.speed_max_mps: expected a value above speed_min_mps"));
  EXPECT_THROW_MSG(load_experiment_config(dir.write("f.yaml", "seed: 1.5\n")), InputError,
                   HasSubstr("seed: expected a whole number"));
}

}  // namespace
}  // namespace ecosim
