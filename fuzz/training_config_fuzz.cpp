// libFuzzer target: the training config reader (what it is fed:
// fuzz/feed/training_config_feed.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/feed/fuzz_input.hpp"
#include "fuzz/feed/training_config_feed.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ecosim::fuzz::feed_training_config(ecosim::fuzz::as_text(data, size));
  return 0;
}
