#include "config/yaml_reader.hpp"

#include <cmath>
#include <map>
#include <optional>

#include "config/key_sections.hpp"
#include "util/canonical_path.hpp"
#include "util/errors.hpp"
#include "util/number_text.hpp"
#include "util/text_file.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

std::string mark_text(const std::string& source, const YAML::Mark& m) {
  if (m.is_null()) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// The most values a YAML text may hold once its aliases are followed: ecosim's files hold hundreds.
// An alias (*name) stands for a whole copy of its anchor (&name), so nested aliases multiply:
// 460 bytes of them (the "billion laughs" shape) stood for 10^8 values, and every walk over the
// tree took minutes (issue 33 D). The first walk, the check below, counts and stops.
constexpr std::size_t kMaxYamlValues = 100000;

// yaml-cpp keeps every pair of a map with a repeated key and finds the first: a value written
// twice would be read silently from its first spelling. Any repetition, at any depth, is an error.
// `budget` counts the values visited, aliases followed.
void expect_unique_keys(const YAML::Node& node, const std::string& source, const std::string& where,
                        std::size_t& budget) {
  if (budget == 0) {
    throw InputError(mark_text(source, node.Mark()) + ": expected at most " +
                     std::to_string(kMaxYamlValues) +
                     " values, found more once its aliases are followed (each *alias stands for a "
                     "copy of its &anchor; ecosim's files need none)");
  }
  --budget;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      expect_unique_keys(node[i], source, where + "[" + std::to_string(i) + "]", budget);
    }
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    const std::string dotted = where.empty() ? key : where + "." + key;
    const auto [first, fresh] = seen.emplace(key, kv.first.Mark());
    if (!fresh) {
      throw InputError(mark_text(source, kv.first.Mark()) + ": " + dotted +
                       ": expected each key once, found it again (first at line " +
                       std::to_string(first->second.line + 1) + ")");
    }
    expect_unique_keys(kv.second, source, dotted, budget);
  }
}

void expect_unique_keys(const YAML::Node& node, const std::string& source,
                        const std::string& where) {
  std::size_t budget = kMaxYamlValues;
  expect_unique_keys(node, source, where, budget);
}

// A whole number in decimal, as `--seed 010` reads it and YAML 1.2 does: yaml-cpp's conversion
// reads "010" as octal 8 and "0x10" as 16 (issue 33 O).
std::optional<std::int64_t> decimal(const std::string& text) { return parse_whole_number(text); }

}  // namespace

std::string describe_yaml_node(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "nothing";
  }
}

YamlReader::YamlReader(YAML::Node node, std::shared_ptr<const std::filesystem::path> file,
                       std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlReader YamlReader::load_text(const std::string& text, const std::string& source) {
  auto file = std::make_shared<const std::filesystem::path>(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(mark_text(file->string(), e.mark) +
                     ": expected valid YAML, found a syntax error: " + e.msg);
  }
  YamlReader r(root, file, "");
  if (!root.IsMap()) {
    throw InputError(mark_text(file->string(), root.Mark()) +
                     ": expected a map of settings at the top level, found " +
                     describe_yaml_node(root));
  }
  expect_unique_keys(root, file->string(), "");
  return r;
}

YamlReader YamlReader::load_file(const std::filesystem::path& path) {
  return load_text(read_text_file(path), path.string());
}

YamlReader YamlReader::load_file(const std::filesystem::path& path,
                                 const std::vector<std::string>& sets) {
  YamlReader r = load_file(path);
  if (sets.empty()) return r;
  auto parsed = std::make_shared<std::vector<std::pair<std::string, std::string>>>();
  for (const std::string& set : sets) {
    const std::size_t eq = set.find('=');
    const std::string key = set.substr(0, eq);
    if (eq == std::string::npos || key.empty() || key.front() == '.' || key.back() == '.' ||
        key.find("..") != std::string::npos) {
      throw InputError("--set " + set + ": expected KEY=VALUE with a dotted key of " +
                       path.string() + " (e.g. seed=7), found '" + set + "'");
    }
    YAML::Node value;
    try {
      value = YAML::Load(set.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      throw InputError("--set " + set + ": expected a YAML value, found a syntax error: " + e.msg);
    }
    // The file's rules for the value too: each key once, and a bounded size (issue 33 E, D).
    expect_unique_keys(value, "--set " + set, key);
    // Walks down the dotted key through handles (YAML::Node is one), making missing maps.
    const std::vector<std::string> parts = split_path(key);
    YAML::Node at = r.node_;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!at[parts[i]].IsMap()) at[parts[i]] = YAML::Node(YAML::NodeType::Map);
      at.reset(at[parts[i]]);
    }
    at[parts.back()] = value;
    parsed->emplace_back(key, set);
  }
  r.sets_ = std::move(parsed);
  return r;
}

YamlReader YamlReader::sub(YAML::Node node, std::string path) const {
  YamlReader r(std::move(node), file_, std::move(path));
  r.sets_ = sets_;
  return r;
}

std::string YamlReader::position(const YAML::Mark& m, const std::string& dotted_key) const {
  if (sets_) {
    for (const auto& [key, text] : *sets_) {
      if (dotted_key == key || dotted_key.rfind(key + ".", 0) == 0 ||
          dotted_key.rfind(key + "[", 0) == 0) {
        return "--set " + text;
      }
      // A section the setting made (it has no place in the file).
      if (m.is_null() && key.rfind(dotted_key + ".", 0) == 0) return "--set " + text;
    }
    // A section of the file that a setting changed part of: both are named (issue 33 O:
    // `--set traffic.mix.level0=1` made the mix sum to 1.85, and the file's line took the blame).
    std::string changed;
    for (const auto& [key, text] : *sets_) {
      if (key.rfind(dotted_key + ".", 0) == 0) changed += (changed.empty() ? "" : ", ") + text;
    }
    if (!changed.empty()) return mark_text(file_->string(), m) + " with --set " + changed;
  }
  return mark_text(file_->string(), m);
}

std::string YamlReader::dotted(std::string_view key) const {
  if (key.empty()) return path_.empty() ? "(top level)" : path_;
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string YamlReader::where(std::string_view key) const {
  YAML::Mark m = node_.Mark();
  if (!key.empty() && node_.IsMap()) {
    const YAML::Node v = node_[std::string(key)];
    if (v.IsDefined()) m = v.Mark();
  }
  return position(m, dotted(key)) + ": " + dotted(key);
}

void YamlReader::fail(std::string_view key, const std::string& expected,
                      const std::string& found) const {
  throw InputError(where(key) + ": expected " + expected + ", found " + found);
}

void YamlReader::expect_keys(std::initializer_list<std::string_view> allowed) const {
  expect_keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlReader::expect_keys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail({}, "a map", describe_yaml_node(node_));
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    bool known = false;
    for (const auto& a : allowed) known = known || a == k;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(position(it->first.Mark(), dotted(k)) + ": " + dotted(k) +
                       ": expected one of the keys " + list + ", found unknown key '" + k + "'");
    }
  }
}

bool YamlReader::has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined();
}

YAML::Node YamlReader::value(std::string_view key, const char* expected) const {
  const YAML::Node v = node_[std::string(key)];
  if (!v.IsDefined()) {
    throw InputError(position(node_.Mark(), dotted(key)) + ": " + dotted(key) + ": expected " +
                     expected + ", found no such key");
  }
  return v;
}

double YamlReader::number(std::string_view key) const {
  const YAML::Node v = value(key, "a number");
  double d = 0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, d) || !std::isfinite(d)) {
    fail(key, "a finite number", describe_yaml_node(v));
  }
  return d;
}

double YamlReader::number_or(std::string_view key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlReader::positive_number(std::string_view key) const {
  const double d = number(key);
  if (!(d > 0)) fail(key, "a number > 0", number_text(d));
  return d;
}

double YamlReader::number_in(std::string_view key, double lo, double hi) const {
  const double d = number(key);
  if (d < lo || d > hi) {
    fail(key, "a number in [" + number_text(lo) + ", " + number_text(hi) + "]", number_text(d));
  }
  return d;
}

double YamlReader::number_in_or(std::string_view key, double lo, double hi, double fallback) const {
  return has(key) ? number_in(key, lo, hi) : fallback;
}

std::int64_t YamlReader::positive_integer(std::string_view key) const {
  const YAML::Node v = value(key, "a positive integer");
  const std::optional<std::int64_t> i = v.IsScalar() ? decimal(v.Scalar()) : std::nullopt;
  if (!i || *i <= 0) fail(key, "a positive integer", describe_yaml_node(v));
  return *i;
}

std::int64_t YamlReader::whole_number_in(std::string_view key, std::int64_t lo,
                                         std::int64_t hi) const {
  const std::string expected =
      "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const YAML::Node v = value(key, expected.c_str());
  std::int64_t i = 0;
  double d = 0;
  if (const auto parsed = v.IsScalar() ? decimal(v.Scalar()) : std::nullopt) {
    i = *parsed;
  } else if (v.IsScalar() && YAML::convert<double>::decode(v, d) && std::isfinite(d) &&
             d == std::floor(d) && std::abs(d) < 9.2e18) {
    // Whole numbers written as decimals ("25.0", "1e3") were accepted when keys were read as
    // doubles; they still are.
    i = static_cast<std::int64_t>(d);
  } else {
    fail(key, expected, describe_yaml_node(v));
  }
  if (i < lo || i > hi) fail(key, expected, std::to_string(i));
  return i;
}

std::string YamlReader::string(std::string_view key) const {
  const YAML::Node v = value(key, "a string");
  if (!v.IsScalar() || v.Scalar().empty()) fail(key, "a non-empty string", describe_yaml_node(v));
  return v.Scalar();
}

std::vector<std::string> YamlReader::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

std::vector<YamlReader> YamlReader::items(std::string_view key) const {
  const YAML::Node v = value(key, "a sequence of maps");
  if (!v.IsSequence()) fail(key, "a sequence of maps", describe_yaml_node(v));
  std::vector<YamlReader> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string name = dotted(key) + "[" + std::to_string(i) + "]";
    if (!v[i].IsMap()) {
      throw InputError(position(v[i].Mark(), name) + ": " + name + ": expected a map, found " +
                       describe_yaml_node(v[i]));
    }
    out.push_back(sub(v[i], name));
  }
  return out;
}

std::vector<std::string> YamlReader::strings(std::string_view key) const {
  const YAML::Node v = value(key, "a sequence of strings");
  if (v.IsScalar()) return {string(key)};
  if (!v.IsSequence() || v.size() == 0) {
    fail(key, "a non-empty sequence of strings", describe_yaml_node(v));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].IsScalar() || v[i].Scalar().empty()) {
      throw InputError(position(v[i].Mark(), dotted(key)) + ": " + dotted(key) + "[" +
                       std::to_string(i) + "]: expected a non-empty string, found " +
                       describe_yaml_node(v[i]));
    }
    out.push_back(v[i].Scalar());
  }
  return out;
}

std::vector<std::int64_t> YamlReader::whole_numbers_in(std::string_view key, std::int64_t lo,
                                                       std::int64_t hi) const {
  const std::string expected = "a non-empty sequence of whole numbers in [" + std::to_string(lo) +
                               ", " + std::to_string(hi) + "]";
  const YAML::Node v = value(key, expected.c_str());
  if (!v.IsSequence() || v.size() == 0) fail(key, expected, describe_yaml_node(v));
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::int64_t n = 0;
    if (!v[i].IsScalar() || !YAML::convert<std::int64_t>::decode(v[i], n) || n < lo || n > hi) {
      throw InputError(position(v[i].Mark(), dotted(key)) + ": " + dotted(key) + "[" +
                       std::to_string(i) + "]: expected a whole number in [" + std::to_string(lo) +
                       ", " + std::to_string(hi) + "], found " + describe_yaml_node(v[i]));
    }
    out.push_back(n);
  }
  return out;
}

std::string YamlReader::string_or(std::string_view key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::filesystem::path YamlReader::file_path(std::string_view key) const {
  const std::filesystem::path p = string(key);
  return canonical_path(p.is_absolute() ? p : file_->parent_path() / p);
}

YamlReader YamlReader::child(std::string_view key) const {
  const YAML::Node v = value(key, "a map");
  if (!v.IsMap()) fail(key, "a map", describe_yaml_node(v));
  return sub(v, dotted(key));
}

YamlReader YamlReader::child_or_empty(std::string_view key) const {
  if (!has(key)) return sub(YAML::Node(YAML::NodeType::Map), dotted(key));
  return child(key);
}

std::pair<double, double> YamlReader::range_or(std::string_view key, double min, double max,
                                               std::pair<double, double> fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = node_[std::string(key)];
  const std::string expected =
      "a number or a range [lo, hi] within [" + number_text(min) + ", " + number_text(max) + "]";
  double lo = 0, hi = 0;
  if (v.IsScalar() && YAML::convert<double>::decode(v, lo) && std::isfinite(lo)) {
    hi = lo;
  } else if (v.IsSequence() && v.size() == 2 && v[0].IsScalar() && v[1].IsScalar() &&
             YAML::convert<double>::decode(v[0], lo) && YAML::convert<double>::decode(v[1], hi) &&
             std::isfinite(lo) && std::isfinite(hi)) {
  } else {
    fail(key, expected, describe_yaml_node(v));
  }
  if (lo < min || hi > max || lo > hi) {
    fail(key, expected, "[" + number_text(lo) + ", " + number_text(hi) + "]");
  }
  return {lo, hi};
}

}  // namespace ecosim
