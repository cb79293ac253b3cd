#pragma once
// Feeds bytes to the policy file reader (src/policy/policy_file: read_policy_file through
// load_policy). The input is a policy file without its CRC-32 trailer (fuzz/feed/fuzz_input.hpp).
// Shared by fuzz/policy_file_fuzz.cpp and the regression test.
#include <memory>
#include <string_view>

#include "fuzz/feed/fuzz_input.hpp"
#include "fuzz/feed/scratch_files.hpp"
#include "policy/policy_file.hpp"
#include "util/errors.hpp"

namespace ecosim::fuzz {

// True if the reader accepted the input; ecosim::Error is a rejection, anything else a finding.
inline bool feed_policy_file(std::string_view bytes) {
  const auto path = write_scratch_file("fuzz.policy", with_crc32(bytes));
  try {
    const auto fallback = std::make_shared<ConstantPolicy>(Action::Maintain);
    const auto policy = load_policy(path, 0, fallback);
    (void)policy->size();
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace ecosim::fuzz
