#include "training/training_config.hpp"

#include <yaml-cpp/yaml.h>

#include "config/yaml_reader.hpp"
#include "util/errors.hpp"

namespace ecosim {

TrainingConfig load_training_config(const std::filesystem::path& path) {
  TrainingConfig c;
  c.experiment = load_experiment_config(path, true);
  const YamlReader y = YamlReader::load_file(path);
  const YamlReader t = y.child("training");
  t.expect_keys({"name", "observations", "min_visits", "block_episodes", "checkpoint_episodes",
                 "policy", "checkpoint", "learner"});
  c.name = t.string("name");
  c.observations = static_cast<int>(t.positive_integer("observations"));
  if (c.observations != kLevelKObservations && c.observations != kAvObservations) {
    t.fail("observations", "11 or 13", std::to_string(c.observations));
  }
  c.min_visits = static_cast<int>(t.number_in_or("min_visits", 0, 1e9, c.min_visits));
  if (t.has("block_episodes"))
    c.block_episodes = static_cast<int>(t.positive_integer("block_episodes"));
  if (t.has("checkpoint_episodes")) {
    c.checkpoint_episodes = static_cast<int>(t.positive_integer("checkpoint_episodes"));
  }
  if (c.checkpoint_episodes % c.block_episodes != 0) {
    t.fail("checkpoint_episodes",
           "a multiple of block_episodes (" + std::to_string(c.block_episodes) + ")",
           std::to_string(c.checkpoint_episodes));
  }
  c.policy_out = t.file_path("policy");
  c.checkpoint = t.has("checkpoint") ? t.file_path("checkpoint")
                                     : std::filesystem::path(c.policy_out.string() + ".checkpoint");
  const YamlReader l = t.child_or_empty("learner");
  l.expect_keys({"epsilon", "gamma0", "gamma_tau_steps", "trace_threshold"});
  c.learner.epsilon = l.number_in_or("epsilon", 1e-9, 1, c.learner.epsilon);
  c.learner.gamma0 = l.number_in_or("gamma0", 0, 1, c.learner.gamma0);
  c.learner.gamma_tau_steps = l.number_in_or("gamma_tau_steps", 1, 1e15, c.learner.gamma_tau_steps);
  c.learner.trace_threshold = l.number_in_or("trace_threshold", 0, 1, c.learner.trace_threshold);
  if (c.experiment.sumocfg.empty()) {
    y.fail("scenario", "the .sumocfg of the training scenario", "no such key");
  }
  if (c.experiment.out.empty())
    y.fail("record", "record.out, the database for the learning curves", "none");
  return c;
}

std::string resolved_training_yaml(const TrainingConfig& c) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap << YAML::Key << "training" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << c.name;
  e << YAML::Key << "observations" << YAML::Value << c.observations;
  e << YAML::Key << "min_visits" << YAML::Value << c.min_visits;
  e << YAML::Key << "block_episodes" << YAML::Value << c.block_episodes;
  e << YAML::Key << "checkpoint_episodes" << YAML::Value << c.checkpoint_episodes;
  e << YAML::Key << "policy" << YAML::Value << c.policy_out.string();
  e << YAML::Key << "checkpoint" << YAML::Value << c.checkpoint.string();
  e << YAML::Key << "learner" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "epsilon" << YAML::Value << c.learner.epsilon;
  e << YAML::Key << "gamma0" << YAML::Value << c.learner.gamma0;
  e << YAML::Key << "gamma_tau_steps" << YAML::Value << c.learner.gamma_tau_steps;
  e << YAML::Key << "trace_threshold" << YAML::Value << c.learner.trace_threshold;
  e << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  return resolved_config_yaml(c.experiment) + e.c_str() + "\n";
}

}  // namespace ecosim
