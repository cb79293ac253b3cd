#pragma once
// What a key table needs to know of its keys' names: which sections (nested maps) the dotted names
// imply, which keys each section allows, and how to write keys back into nested maps.
#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>
#include <vector>

#include "config/yaml_reader.hpp"

namespace ecosim {

// The part of a configuration key that does not depend on the struct it fills.
struct KeyInfo {
  std::string name;  // dotted, e.g. "kinematics.speed_min_mps"
  std::string type;  // the values it takes, as the reader's messages and the docs say them
  std::string doc;   // one line
  bool required = false;
};

// "kinematics.speed_min_mps" -> section "kinematics", leaf "speed_min_mps"; "seed" -> "", "seed".
struct KeyName {
  std::string section;
  std::string leaf;
};
KeyName split_key_name(std::string_view dotted);
// "a.b.c" -> {"a", "b", "c"}.
std::vector<std::string> split_path(std::string_view path);

class KeySections {
 public:
  explicit KeySections(const std::vector<const KeyInfo*>& keys);

  // Fails at the first key of the file that no key of the table names, section by section (the
  // message lists the keys allowed there, in table order).
  void check_known(const YamlReader& root) const;
  // The reader of `section` ("" for the top level). A missing section reads as an empty map, or
  // fails if it holds a required key.
  YamlReader open(const YamlReader& root, const std::string& section) const;

 private:
  struct Section {
    std::string path;
    std::vector<std::string> children;  // leaf keys and subsections
    bool required = false;
  };
  const Section* find(const std::string& path) const;

  std::vector<Section> sections_;
};

// Writes dotted keys into nested block maps, opening and closing sections as the names change
// (the keys of a section must follow each other).
class YamlMapWriter {
 public:
  YamlMapWriter();
  // Emits the key and returns the emitter, ready for its value.
  YAML::Emitter& key(std::string_view dotted);
  // The whole text, ending in a newline.
  std::string finish();

 private:
  YAML::Emitter e_;
  std::vector<std::string> open_;  // the sections now open, outermost first
};

}  // namespace ecosim
