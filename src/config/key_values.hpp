#pragma once
// The kinds of value a configuration key takes: how each is said in messages and docs, and the
// readers a key table needs beyond YamlReader's own.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/yaml_reader.hpp"

namespace ecosim {

std::string number_type(double lo, double hi);             // "a number in [0, 100]"
std::string whole_type(std::int64_t lo, std::int64_t hi);  // "a whole number in [1, 2147483647]"
// "a number or a range [lo, hi] within [0, 100]" (and ", whole numbers of cars" with `whole_of`).
std::string range_type(double min, double max, const std::string& whole_of);
std::string choice_type(const std::vector<std::string>& names);  // "'all' or 'none'"
std::string shares_type(const std::vector<std::string>& names);  // "shares of a, b, c summing to 1"

// A range key within [min, max]; with `whole_of` both ends must be whole numbers ("cars").
std::pair<double, double> read_range(const YamlReader& s, std::string_view key, double min,
                                     double max, const std::string& whole_of);
// The index of the string among `names`.
std::size_t read_choice(const YamlReader& s, std::string_view key,
                        const std::vector<std::string>& names);
// A map of shares, one per name, each in [0, 1], summing to 1: empty if the map has none of the
// names, else all of them.
std::vector<double> read_shares(const YamlReader& s, std::string_view key,
                                const std::vector<std::string>& names);

}  // namespace ecosim
