#include "experiment/experiment_config.hpp"

#include "config/yaml_reader.hpp"
#include "experiment/experiment_config_keys.hpp"
#include "util/errors.hpp"
#include "util/number_text.hpp"

namespace ecosim {

ExperimentConfig load_experiment_config(const std::filesystem::path& path,
                                        const std::vector<std::string>& sets) {
  const YamlReader y = YamlReader::load_file(path, sets);
  ExperimentConfig c;
  c.file = path;
  experiment_keys().read(y, c);
  return c;
}

void validate_experiment_config(const ExperimentConfig& c) {
  const std::string where = c.file.string() + ": ";
  if (c.vehicle.empty())
    throw InputError(where + "ego.vehicle: expected a vehicle file, found none");
  if (c.episodes <= 0) throw InputError(where + "episodes: expected a number > 0");
  if (c.episode_steps <= 0) throw InputError(where + "episode_steps: expected a number > 0");
  const auto& k = c.kinematics;
  // Changes of 1 s land within the step: at a decision no car is ever on a lane line, so the
  // add-on could never see a scenario start (issue 20).
  if (c.ego_addon != EgoAddon::None && lane_change_steps(k) < 2) {
    throw InputError(where +
                     "ego.addon: expected none with kinematics.lane_change_s = 1 (the "
                     "add-on sees a lane change of the other car only while it is under way, "
                     "which takes 2 s), found return_to_lane");
  }
  if (c.initial_speed_min_mps < k.speed_min_mps || c.initial_speed_max_mps > k.speed_max_mps) {
    throw InputError(where + "initial_state.speed_mps: expected a range within the speed bounds [" +
                     number_text(k.speed_min_mps) + ", " + number_text(k.speed_max_mps) + "]");
  }
}

std::string resolved_config_yaml(const ExperimentConfig& c) { return experiment_keys().yaml(c); }

}  // namespace ecosim
