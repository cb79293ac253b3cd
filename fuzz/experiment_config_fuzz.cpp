// libFuzzer target: the experiment config reader (what it is fed:
// fuzz/feed/experiment_config_feed.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/feed/experiment_config_feed.hpp"
#include "fuzz/feed/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ecosim::fuzz::feed_experiment_config(ecosim::fuzz::as_text(data, size));
  return 0;
}
