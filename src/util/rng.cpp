#include "util/rng.hpp"

#include <array>

namespace ecosim {

Rng Rng::for_stream(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32),
                    0x65636f73u /* "ecos" */};
  std::uint64_t s = 0;
  std::array<std::uint32_t, 2> words{};
  seq.generate(words.begin(), words.end());
  s = (static_cast<std::uint64_t>(words[0]) << 32) | words[1];
  return Rng(s);
}

}  // namespace ecosim
