#include "training/training_config.hpp"

#include "config/yaml_reader.hpp"
#include "plan/command_inputs.hpp"
#include "training/training_config_keys.hpp"
#include "util/file_kind.hpp"

namespace ecosim {

TrainingConfig load_training_config(const std::filesystem::path& path,
                                    const std::vector<std::string>& sets) {
  const YamlReader y = YamlReader::load_file(path, sets);
  TrainingConfig c;
  c.experiment.file = path;
  training_keys().read(y, c);
  return c;
}

ExperimentConfig load_run_or_training_config(const std::filesystem::path& sumocfg,
                                             const std::filesystem::path& file,
                                             const std::vector<std::string>& sets) {
  if (!file.empty() && file_exists(file) && YamlReader::load_file(file).has("training")) {
    return run_config_of(sumocfg, load_training_config(file, sets).experiment);
  }
  return load_run_config(sumocfg, file, sets);
}

std::string resolved_training_yaml(const TrainingConfig& c) { return training_keys().yaml(c); }

}  // namespace ecosim
