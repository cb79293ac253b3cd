#pragma once
// Every key of a training file (docs/training.md): the experiment's keys
// (experiment/experiment_config_keys.hpp) and the `training` section, with the checks of both.
#include "config/key_table.hpp"
#include "training/training_config.hpp"

namespace ecosim {

const KeyTable<TrainingConfig>& training_keys();

}  // namespace ecosim
