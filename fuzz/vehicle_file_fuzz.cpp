// libFuzzer target: the vehicle file reader (what it is fed: fuzz/feed/vehicle_file_feed.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/feed/fuzz_input.hpp"
#include "fuzz/feed/vehicle_file_feed.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ecosim::fuzz::feed_vehicle_file(ecosim::fuzz::as_text(data, size));
  return 0;
}
