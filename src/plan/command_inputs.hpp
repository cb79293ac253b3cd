#pragma once
// What commands read from their arguments before they make a plan: the configuration beside a
// scenario, and the text of the --cars and --shard options.
#include <filesystem>
#include <string>
#include <utility>

#include "experiment/experiment_config.hpp"

namespace ecosim {

// The experiment configuration of `ecosim run SCENARIO`: `config_file` if given, else
// experiment.yaml beside the .sumocfg; its scenario is SCENARIO (absolute), its vehicle the
// shipped default unless it names one.
ExperimentConfig load_run_config(const std::filesystem::path& sumocfg,
                                 const std::filesystem::path& config_file,
                                 const std::vector<std::string>& sets = {});
// The same for a configuration already read (a training file's experiment, run_command.cpp).
ExperimentConfig run_config_of(const std::filesystem::path& sumocfg, ExperimentConfig c);

// "25" or "21-30" (0..200): the --cars option.
std::pair<int, int> parse_cars(const std::string& text);
// "I/N" with 0 <= I < N: the --shard option; empty text is 0/1.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace ecosim
