#include "experiment/experiment_config.hpp"

#include "experiment/experiment_config_keys.hpp"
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

TEST(ExperimentConfig, AbsentKeysTakeTheStructDefaults) {
  test::TempDir dir;
  const auto c = load_experiment_config(dir.write("empty.yaml", "{}\n"));
  const ExperimentConfig d;
  EXPECT_EQ(c.seed, d.seed);
  EXPECT_EQ(c.episodes, d.episodes);
  EXPECT_EQ(c.cars_max, d.cars_max);
  EXPECT_EQ(c.mix, d.mix);
  EXPECT_EQ(c.level_policy, d.level_policy);
  EXPECT_EQ(c.reward.w1, d.reward.w1);
  EXPECT_EQ(c.record_steps, RecordSteps::All);
  EXPECT_TRUE(c.vehicle.empty());
  // Unset paths are left out of the resolved YAML; every other key is written.
  const std::string text = resolved_config_yaml(c);
  EXPECT_EQ(text.find("vehicle:"), std::string::npos);
  EXPECT_EQ(text.find("scenario:"), std::string::npos);
  EXPECT_NE(text.find("  energy_rate_clip: 50\n"), std::string::npos);
}

TEST(ExperimentConfig, UnknownKeysListTheAllowedOnes) {
  test::TempDir dir;
  EXPECT_THROW_MSG(
      load_experiment_config(dir.write("a.yaml", "training: {name: x}\n")), InputError,
      HasSubstr(
          "a.yaml:1:1: training: expected one of the keys scenario, seed, episodes, "
          "episode_steps, traffic, ego, addon, initial_state, kinematics, observation, reward, "
          "fleet, record, found unknown key 'training'"));
  EXPECT_THROW_MSG(load_experiment_config(dir.write("b.yaml", "reward: {w6: 1}\n")), InputError,
                   HasSubstr("reward.w6: expected one of the keys w1, w2, w3, w4, w5, "
                             "nominal_speed_mps, nominal_accel_mps2, energy_floor_j, "
                             "energy_rate_clip, found unknown key 'w6'"));
  EXPECT_THROW_MSG(
      load_experiment_config(dir.write("c.yaml", "traffic: {policies: {level3: x}}\n")), InputError,
      HasSubstr("traffic.policies.level3: expected one of the keys level0, level1, "
                "level2, found unknown key 'level3'"));
}

TEST(ExperimentConfig, OutOfRangeValuesNameKeyRangeAndValue) {
  test::TempDir dir;
  const auto fails = [&](const std::string& text, const std::string& message) {
    EXPECT_THROW_MSG(load_experiment_config(dir.write("x.yaml", text)), InputError,
                     HasSubstr(message));
  };
  fails("seed: -1\n", "seed: expected a whole number in [0, 9007199254740992], found -1");
  fails("episodes: 0\n", "episodes: expected a whole number in [1, 2147483647], found 0");
  fails("episodes: 3000000000\n",
        "episodes: expected a whole number in [1, 2147483647], found 3000000000");
  fails("episode_steps: many\n",
        "episode_steps: expected a whole number in [1, 86400], found 'many'");
  fails("traffic: {cars: 201}\n",
        "traffic.cars: expected a number or a range [lo, hi] within [0, 200], found [201, 201]");
  fails("traffic: {cars: [20.5, 30]}\n",
        "traffic.cars: expected whole numbers of cars, found 20.5, 30");
  fails("traffic: {mix: {level0: 1.5, level1: 0, level2: 0}}\n",
        "traffic.mix.level0: expected a number in [0, 1], found 1.5");
  fails("ego: {soc_start_pct: [10, 101]}\n",
        "ego.soc_start_pct: expected a number or a range [lo, hi] within [0, 100]");
  fails("ego: {policy: ''}\n", "ego.policy: expected a non-empty string, found ''");
  fails("kinematics: {accel_mps2: 21}\n",
        "kinematics.accel_mps2: expected a number in [0, 20], found 21");
  fails("reward: {nominal_accel_mps2: 0}\n",
        "reward.nominal_accel_mps2: expected a number in [1e-06, 100], found 0");
  fails("observation: {close_m: 50}\n",
        "observation.nominal_m: expected a value above close_m, found 40");
}

TEST(ExperimentConfig, WholeNumbersWrittenAsDecimalsAreStillAccepted) {
  test::TempDir dir;
  const auto c = load_experiment_config(
      dir.write("w.yaml", "seed: 9007199254740992\nepisodes: 5.0\ntraffic: {cars: [21.0, 30]}\n"));
  EXPECT_EQ(c.seed, std::uint64_t{1} << 53);
  EXPECT_EQ(c.episodes, 5);
  EXPECT_EQ(c.cars_min, 21);
}

TEST(ExperimentConfig, DefaultsReadBackToThemselves) {
  test::TempDir dir;
  const std::string text =
      resolved_config_yaml(load_experiment_config(dir.write("d.yaml", "{}\n")));
  EXPECT_EQ(resolved_config_yaml(load_experiment_config(dir.write("r.yaml", text))), text);
}

TEST(ExperimentConfig, ThePolicySpecKeepsBuiltInNamesAndResolvesFiles) {
  const auto y = YamlReader::load_text("a: constant:maintain\nb: p/x.policy\n", "/d/e.yaml");
  EXPECT_EQ(read_policy_spec(y, "a", "level0"), "constant:maintain");
  EXPECT_EQ(read_policy_spec(y, "b", "level0"), "/d/p/x.policy");
  EXPECT_EQ(read_policy_spec(y, "c", "level0"), "level0");
}

// Issue 20: the add-on sees other cars' changes only while they are under way (2 s).
TEST(ExperimentConfig, TheAddOnWithOneSecondLaneChangesIsRefused) {
  ExperimentConfig c;
  c.vehicle = "v.yaml";
  c.ego_addon = EgoAddon::ReturnToLane;
  EXPECT_NO_THROW(validate_experiment_config(c));
  c.kinematics.lane_change_s = 1;
  EXPECT_THROW_MSG(validate_experiment_config(c), InputError,
                   HasSubstr("ego.addon: expected none with kinematics.lane_change_s = 1"));
}

}  // namespace
}  // namespace ecosim
