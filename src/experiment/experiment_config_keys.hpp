#pragma once
// Every key of an experiment file (docs/experiment-config.md), declared once: read by
// load_experiment_config, written by resolved_config_yaml, and extended by the training file's
// table (training/training_config_keys.hpp).
#include <string>
#include <string_view>

#include "config/key_table.hpp"
#include "experiment/experiment_config.hpp"

namespace ecosim {

// The keys in the order of the resolved YAML, with the cross-field checks.
const KeyTable<ExperimentConfig>& experiment_keys();

// A policy key of an experiment file: a built-in name as written, a file path made absolute
// relative to the file's directory.
std::string read_policy_spec(const YamlReader& y, std::string_view key,
                             const std::string& fallback);

}  // namespace ecosim
