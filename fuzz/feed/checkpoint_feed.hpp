#pragma once
// Feeds bytes to the training checkpoint reader (src/training/checkpoint read_checkpoint). The
// input is a checkpoint without its CRC-32 trailer (fuzz/feed/fuzz_input.hpp), made for the
// configuration identity kFuzzCheckpointIdentity (the seeds of fuzz/make_binary_seeds.cpp).
// Shared by fuzz/checkpoint_fuzz.cpp and the regression test.
#include <string_view>

#include "fuzz/feed/fuzz_input.hpp"
#include "fuzz/feed/scratch_files.hpp"
#include "training/checkpoint.hpp"
#include "util/errors.hpp"

namespace ecosim::fuzz {

inline constexpr const char* kFuzzCheckpointIdentity = "fuzz: a training configuration\n";

// True if the reader accepted the input; ecosim::Error is a rejection, anything else a finding.
inline bool feed_checkpoint(std::string_view bytes) {
  const auto path = write_scratch_file("fuzz.checkpoint", with_crc32(bytes));
  // The policy step at every observation makes reading a policy use the restored step counts and
  // greedy actions, not only the stored probabilities.
  JaakkolaParams params;
  params.policy_step = PolicyStep::All;
  JaakkolaLearner learner(params);
  try {
    if (!read_checkpoint(path, kFuzzCheckpointIdentity, learner)) return false;
  } catch (const Error&) {
    return false;
  }
  for (const auto& [o, e] : learner.table()) {
    (void)learner.policy(o);
    (void)learner.value(o);
  }
  return true;
}

}  // namespace ecosim::fuzz
