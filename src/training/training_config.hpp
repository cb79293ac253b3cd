#pragma once
// A training configuration (docs/training.md): an experiment configuration (scenario, traffic,
// reward, ...) plus a `training` section. `episodes` is the number of training episodes and
// `record.out` the database for the learning curves.
#include <filesystem>
#include <string>

#include "experiment/experiment_config.hpp"
#include "rl/jaakkola_learner.hpp"

namespace ecosim {

struct TrainingConfig {
  ExperimentConfig experiment;
  std::string name;                        // e.g. "level1"
  int observations = kLevelKObservations;  // 11 (level-k, AV w/o e) or 13 (AV w/ e)
  int min_visits = 20;             // [paper] states visited fewer times get the level-0 policy
  int block_episodes = 500;        // learning-curve block
  int checkpoint_episodes = 1000;  // a multiple of block_episodes
  std::filesystem::path policy_out;
  std::filesystem::path checkpoint;
  JaakkolaParams learner;
};

// `sets`: "dotted.key=value" settings from the command line (`ecosim train --set`), in place of the
// file's (YamlReader::load_file).
TrainingConfig load_training_config(const std::filesystem::path& path,
                                    const std::vector<std::string>& sets = {});
// The experiment of `ecosim run SCENARIO --config FILE` (and of ecosim.Env): FILE may be a
// training file, an experiment file plus a `training` section, read as the experiment it holds
// (the section is checked with the training key table and not used), so that a training's world
// (traffic, n_c, reward) can be run with a frozen policy without a copy of the file; otherwise as
// load_run_config reads an experiment file (FILE empty: experiment.yaml beside SCENARIO).
ExperimentConfig load_run_or_training_config(const std::filesystem::path& sumocfg,
                                             const std::filesystem::path& file,
                                             const std::vector<std::string>& sets = {});
// The resolved configuration: the experiment's keys and the training section.
std::string resolved_training_yaml(const TrainingConfig& c);

}  // namespace ecosim
