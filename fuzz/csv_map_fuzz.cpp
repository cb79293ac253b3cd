// libFuzzer target: the csv map reader (what it is fed: fuzz/feed/csv_map_feed.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/feed/csv_map_feed.hpp"
#include "fuzz/feed/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ecosim::fuzz::feed_csv_map(ecosim::fuzz::as_text(data, size));
  return 0;
}
