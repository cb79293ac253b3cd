#include "training/training_config.hpp"

#include "config/yaml_reader.hpp"
#include "training/training_config_keys.hpp"

namespace ecosim {

TrainingConfig load_training_config(const std::filesystem::path& path,
                                    const std::vector<std::string>& sets) {
  const YamlReader y = YamlReader::load_file(path, sets);
  TrainingConfig c;
  c.experiment.file = path;
  training_keys().read(y, c);
  return c;
}

std::string resolved_training_yaml(const TrainingConfig& c) { return training_keys().yaml(c); }

}  // namespace ecosim
