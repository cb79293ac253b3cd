// libFuzzer target: the policy file reader (what it is fed: fuzz/feed/policy_file_feed.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/feed/fuzz_input.hpp"
#include "fuzz/feed/policy_file_feed.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ecosim::fuzz::feed_policy_file(ecosim::fuzz::as_text(data, size));
  return 0;
}
