#pragma once
// The experiment configuration (docs/experiment-config.md): one YAML file beside the scenario's
// .sumocfg, parsed once, every key checked; command-line overrides are applied to this struct.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "driving/actions.hpp"
#include "driving/observation.hpp"
#include "driving/reward.hpp"

namespace ecosim {

enum class RecordSteps { All, None };

// What wraps the ego's driver: nothing, or the paper's safety add-on (issue 20,
// policy/return_to_lane_driver.hpp).
enum class EgoAddon { None, ReturnToLane };

// [chosen] The cars' SOC at the start: the middle of the ego's [paper] range [15, 90] %. The cars
// have no SOC draw of their own, so that counting their energy draws no random number.
inline constexpr double kFleetSocPct = 52.5;

struct ExperimentConfig {
  std::filesystem::path file;     // the YAML it came from
  std::filesystem::path sumocfg;  // the scenario
  std::uint64_t seed = 1;
  int episodes = 10;
  int episode_steps = 200;  // [paper] 200 s of 1-s decisions

  int cars_min = 25, cars_max = 25;                // n_c, uniform in [min, max]
  std::array<double, 3> mix = {0.15, 0.55, 0.30};  // [paper] level-0/1/2 shares per car
  std::array<std::string, 3> level_policy = {"level0", "level0", "level0"};

  std::string ego_policy = "level0";
  double soc_start_min_pct = 15, soc_start_max_pct = 90;  // [paper]
  std::filesystem::path vehicle;                          // vehicle YAML
  EgoAddon ego_addon = EgoAddon::None;
  // The add-on's thresholds [chosen]: the problem-scenario classifier's (one car length; the
  // observation horizon, set from observation.horizon_m when the file does not give it).
  double addon_same_position_m = 6.0;
  double addon_front_range_m = -1;  // < 0: observation.horizon_m

  double initial_min_gap_m = 10;  // [chosen] same-lane bumper gap at the start
  double initial_speed_min_mps = 20, initial_speed_max_mps = 25;  // [chosen]

  Kinematics kinematics;
  ObservationParams observation;
  RewardParams reward;

  // Every car's battery energy on a powertrain of its level's vehicle, from its commanded speed
  // (issue 23; the tables fleet_energy and fleet_cars, docs/results-schema.md). It changes no
  // episode: the cars move as before, their energy is only counted.
  bool fleet_energy = true;
  std::array<std::filesystem::path, 3> fleet_vehicle;  // per level; empty: the ego's vehicle
  double fleet_soc_pct = kFleetSocPct;                 // every car's SOC at the start

  RecordSteps record_steps = RecordSteps::All;
  std::filesystem::path out;
};

// Reads and checks the file (every key: experiment_config_keys.hpp); paths inside it are relative
// to its directory. `sets`: "dotted.key=value" settings from the command line, in place of the
// file's (YamlReader::load_file).
ExperimentConfig load_experiment_config(const std::filesystem::path& path,
                                        const std::vector<std::string>& sets = {});
// Cross-field checks, after command-line overrides; throws InputError.
void validate_experiment_config(const ExperimentConfig& c);
// The complete resolved configuration as YAML, every key with its value: stored in the run row,
// and what identifies a run when the same command is run again.
std::string resolved_config_yaml(const ExperimentConfig& c);

}  // namespace ecosim
