#pragma once
// Feeds bytes to the training configuration reader (src/training/training_config). Shared by
// fuzz/training_config_fuzz.cpp and the regression test.
#include <string_view>

#include "fuzz/feed/scratch_files.hpp"
#include "training/training_config.hpp"
#include "util/errors.hpp"

namespace ecosim::fuzz {

// True if the reader accepted the input; ecosim::Error is a rejection, anything else a finding.
inline bool feed_training_config(std::string_view bytes) {
  const auto path = write_scratch_file("fuzz.train.yaml", bytes);
  try {
    const TrainingConfig c = load_training_config(path);
    (void)resolved_training_yaml(c);  // the writer walks the same key table
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace ecosim::fuzz
