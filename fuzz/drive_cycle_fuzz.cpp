// libFuzzer target: the drive cycle reader (what it is fed: fuzz/feed/drive_cycle_feed.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/feed/drive_cycle_feed.hpp"
#include "fuzz/feed/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ecosim::fuzz::feed_drive_cycle(ecosim::fuzz::as_text(data, size));
  return 0;
}
