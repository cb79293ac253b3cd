#include "config/key_values.hpp"

#include <cmath>

#include "util/number_text.hpp"

namespace ecosim {
namespace {

std::string quoted_list(const std::vector<std::string>& names, const std::string& last_sep) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? last_sep : ", ";
    s += "'" + names[i] + "'";
  }
  return s;
}

}  // namespace

std::string number_type(double lo, double hi) {
  return "a number in [" + number_text(lo) + ", " + number_text(hi) + "]";
}

std::string whole_type(std::int64_t lo, std::int64_t hi) {
  return "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string range_type(double min, double max, const std::string& whole_of) {
  std::string s =
      "a number or a range [lo, hi] within [" + number_text(min) + ", " + number_text(max) + "]";
  if (!whole_of.empty()) s += ", whole numbers of " + whole_of;
  return s;
}

std::string choice_type(const std::vector<std::string>& names) {
  return quoted_list(names, " or ");
}

std::string shares_type(const std::vector<std::string>& names) {
  std::string s = "shares in [0, 1] of ";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i > 0 ? ", " : "") + names[i];
  return s + " that sum to 1";
}

std::pair<double, double> read_range(const YamlReader& s, std::string_view key, double min,
                                     double max, const std::string& whole_of) {
  const auto r = s.range_or(key, min, max, {min, max});
  if (!whole_of.empty() && (r.first != std::floor(r.first) || r.second != std::floor(r.second))) {
    s.fail(key, "whole numbers of " + whole_of,
           number_text(r.first) + ", " + number_text(r.second));
  }
  return r;
}

std::size_t read_choice(const YamlReader& s, std::string_view key,
                        const std::vector<std::string>& names) {
  const std::string v = s.string(key);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == v) return i;
  }
  s.fail(key, choice_type(names), "'" + v + "'");
}

std::vector<double> read_shares(const YamlReader& s, std::string_view key,
                                const std::vector<std::string>& names) {
  const YamlReader m = s.child(key);
  m.expect_keys(names);
  bool any = false;
  for (const auto& n : names) any = any || m.has(n);
  if (!any) return {};
  std::vector<double> v;
  double sum = 0;
  for (const auto& n : names) {
    v.push_back(m.number_in(n, 0, 1));
    sum += v.back();
  }
  if (std::abs(sum - 1.0) > 1e-9) s.fail(key, "shares that sum to 1", number_text(sum));
  return v;
}

}  // namespace ecosim
