#pragma once
// Typed, schema-checked reading of YAML configuration. Every error is an InputError of the form
//   file:line:col: dotted.key: expected X, found Y
// with the line and column (1-based) from yaml-cpp's marks. Unknown keys are rejected.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ecosim {

class YamlReader {
 public:
  // Parses a file; syntax errors become InputErrors with the file, line and column.
  static YamlReader load_file(const std::filesystem::path& path);
  // The same with settings from the command line, each "dotted.key=value" (the value in YAML, e.g.
  // `seed=7`, `training.learner={epsilon: 0.2}`), put in place of the file's value or added
  // before anything is read. Errors about such a key name it as "--set dotted.key=value" instead of
  // a line of the file; relative paths in a value are relative to the file, as in the file.
  static YamlReader load_file(const std::filesystem::path& path,
                              const std::vector<std::string>& sets);
  // Parses text; `source` names it in errors.
  static YamlReader load_text(const std::string& text, const std::string& source);
  YamlReader(const YamlReader&) = default;
  // Deleted: assigning a YAML::Node overwrites the node it refers to, changing the document.
  YamlReader& operator=(const YamlReader&) = delete;

  // Fails unless this node is a map and each of its keys is in `allowed`.
  void expect_keys(std::initializer_list<std::string_view> allowed) const;
  void expect_keys(const std::vector<std::string>& allowed) const;

  bool has(std::string_view key) const;
  double number(std::string_view key) const;  // required, finite
  double number_or(std::string_view key, double fallback) const;
  double positive_number(std::string_view key) const;                  // > 0
  double number_in(std::string_view key, double lo, double hi) const;  // lo <= x <= hi
  double number_in_or(std::string_view key, double lo, double hi, double fallback) const;
  std::int64_t positive_integer(std::string_view key) const;
  // A whole number in [lo, hi] as a 64-bit integer; also written as a whole decimal ("25.0").
  std::int64_t whole_number_in(std::string_view key, std::int64_t lo, std::int64_t hi) const;
  std::string string(std::string_view key) const;
  std::string string_or(std::string_view key, const std::string& fallback) const;
  // A string naming a file; relative paths are taken relative to the YAML file's directory.
  std::filesystem::path file_path(std::string_view key) const;
  YamlReader child(std::string_view key) const;  // a required nested map
  // A nested map if present, else an empty map (so that a whole section may be left out).
  YamlReader child_or_empty(std::string_view key) const;
  // The keys of this map, in the file's order.
  std::vector<std::string> keys() const;
  // A required sequence of maps: one reader per item, named key[0], key[1], ... in messages.
  std::vector<YamlReader> items(std::string_view key) const;
  // A required sequence of non-empty strings (one string stands for a sequence of one).
  std::vector<std::string> strings(std::string_view key) const;
  // A required sequence of whole numbers, each in [lo, hi].
  std::vector<std::int64_t> whole_numbers_in(std::string_view key, std::int64_t lo,
                                             std::int64_t hi) const;
  // A range [lo, hi] written as a sequence of two numbers, or one number meaning [x, x]; each end
  // within [min, max] and lo <= hi.
  std::pair<double, double> range_or(std::string_view key, double min, double max,
                                     std::pair<double, double> fallback) const;

  // "file:line:col: dotted.key" for this node (or one of its keys), for messages of the caller.
  std::string where(std::string_view key = {}) const;
  [[noreturn]] void fail(std::string_view key, const std::string& expected,
                         const std::string& found) const;

  // Dotted path of a key of this node, e.g. "motor.efficiency_map".
  std::string dotted(std::string_view key) const;
  const std::filesystem::path& file() const { return *file_; }
  const YAML::Node& node() const { return node_; }

 private:
  YamlReader(YAML::Node node, std::shared_ptr<const std::filesystem::path> file, std::string path);
  YAML::Node value(std::string_view key, const char* expected) const;  // fails if missing
  YamlReader sub(YAML::Node node, std::string path) const;  // a reader of part of this document
  // "file:line:col" of `m`, or "--set k=v" if the key `dotted_key` is (within) a set one.
  std::string position(const YAML::Mark& m, const std::string& dotted_key) const;

  YAML::Node node_;
  std::shared_ptr<const std::filesystem::path> file_;
  // The --set settings by dotted key (shared by every reader of the document).
  std::shared_ptr<const std::vector<std::pair<std::string, std::string>>> sets_;
  std::string path_;  // dotted path of this node, empty at the root
};

// How a node reads in an error message: "a map", "a sequence", "null" or the quoted scalar.
std::string describe_yaml_node(const YAML::Node& node);

}  // namespace ecosim
