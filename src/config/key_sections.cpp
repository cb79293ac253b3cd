#include "config/key_sections.hpp"

#include <algorithm>

namespace ecosim {

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> parts;
  while (!path.empty()) {
    const auto dot = path.find('.');
    parts.emplace_back(path.substr(0, dot));
    path = dot == std::string_view::npos ? std::string_view{} : path.substr(dot + 1);
  }
  return parts;
}

KeyName split_key_name(std::string_view dotted) {
  const auto dot = dotted.rfind('.');
  if (dot == std::string_view::npos) return {"", std::string(dotted)};
  return {std::string(dotted.substr(0, dot)), std::string(dotted.substr(dot + 1))};
}

KeySections::KeySections(const std::vector<const KeyInfo*>& keys) {
  sections_.push_back({"", {}, true});
  for (const KeyInfo* k : keys) {
    // Walk from the top level to the key, adding each section and each child name once.
    std::string path;
    for (const std::string& part : split_path(k->name)) {
      Section* s = nullptr;
      for (auto& sec : sections_) {
        if (sec.path == path) s = &sec;
      }
      if (std::find(s->children.begin(), s->children.end(), part) == s->children.end()) {
        s->children.push_back(part);
      }
      path = path.empty() ? part : path + "." + part;
      if (path == k->name) break;
      if (find(path) == nullptr) sections_.push_back({path, {}, false});
    }
    // Every section above a required key is required.
    if (k->required) {
      for (auto& sec : sections_) {
        if (k->name.rfind(sec.path + ".", 0) == 0) sec.required = true;
      }
    }
  }
}

const KeySections::Section* KeySections::find(const std::string& path) const {
  for (const auto& s : sections_) {
    if (s.path == path) return &s;
  }
  return nullptr;
}

void KeySections::check_known(const YamlReader& root) const {
  for (const Section& s : sections_) open(root, s.path).expect_keys(s.children);
}

YamlReader KeySections::open(const YamlReader& root, const std::string& section) const {
  if (section.empty()) return root;
  // Recursion rather than a loop: assigning a YamlReader would assign its YAML::Node, which
  // yaml-cpp does by overwriting the node it refers to, changing the document.
  const KeyName n = split_key_name(section);
  const YamlReader parent = open(root, n.section);
  const Section* s = find(section);
  return s != nullptr && s->required ? parent.child(n.leaf) : parent.child_or_empty(n.leaf);
}

YamlMapWriter::YamlMapWriter() {
  e_.SetDoublePrecision(17);
  e_ << YAML::BeginMap;
}

YAML::Emitter& YamlMapWriter::key(std::string_view dotted) {
  const KeyName n = split_key_name(dotted);
  const std::vector<std::string> parts = split_path(n.section);
  std::size_t common = 0;
  while (common < open_.size() && common < parts.size() && open_[common] == parts[common]) ++common;
  while (open_.size() > common) {
    e_ << YAML::EndMap;
    open_.pop_back();
  }
  while (open_.size() < parts.size()) {
    e_ << YAML::Key << parts[open_.size()] << YAML::Value << YAML::BeginMap;
    open_.push_back(parts[open_.size()]);
  }
  e_ << YAML::Key << n.leaf << YAML::Value;
  return e_;
}

std::string YamlMapWriter::finish() {
  while (!open_.empty()) {
    e_ << YAML::EndMap;
    open_.pop_back();
  }
  e_ << YAML::EndMap;
  return std::string(e_.c_str()) + "\n";
}

}  // namespace ecosim
