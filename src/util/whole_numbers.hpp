#pragma once
// Whole numbers from text and their limits, one definition for every reader (configuration keys,
// campaign files, command-line options), so that a value out of range is an error everywhere and
// never wraps.
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

namespace ecosim {

// The largest count (episodes, steps, ...): counts are stored in `int`.
constexpr std::int64_t kMaxCount = std::numeric_limits<int>::max();
// The longest episode, in 1-s steps (a day): routes are made long enough for it
// (traffic/sumo_scenario.hpp, route_laps).
constexpr std::int64_t kMaxEpisodeSteps = 86400;
// The largest seed: seeds were doubles once, exact up to 2^53.
constexpr std::int64_t kMaxSeed = std::int64_t{1} << 53;

// The whole number `text` spells (an optional '-' or '+' and decimal digits, nothing else), or
// none if it spells something else or lies outside 64 bits.
std::optional<std::int64_t> parse_whole_number(std::string_view text);

}  // namespace ecosim
