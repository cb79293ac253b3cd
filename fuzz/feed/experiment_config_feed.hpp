#pragma once
// Feeds bytes to the experiment configuration reader (src/experiment/experiment_config), as the
// experiment.yaml of a scenario. Shared by fuzz/experiment_config_fuzz.cpp and the regression test.
#include <string_view>

#include "experiment/experiment_config.hpp"
#include "fuzz/feed/scratch_files.hpp"
#include "util/errors.hpp"

namespace ecosim::fuzz {

// True if the reader accepted the input; its documented errors (ecosim::Error) are a rejection,
// anything else escapes and is a finding.
inline bool feed_experiment_config(std::string_view bytes) {
  const auto path = write_scratch_file("experiment.yaml", bytes);
  try {
    const ExperimentConfig c = load_experiment_config(path);
    (void)resolved_config_yaml(c);  // the writer walks the same key table
    validate_experiment_config(c);
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace ecosim::fuzz
