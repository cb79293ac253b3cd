#pragma once
// A table of configuration keys, each declared once: its dotted name, what values it takes, a
// one-line doc and the field of the configuration struct C it fills. The same table reads a YAML
// file (rejecting keys it does not list, section by section), writes the resolved YAML (every key
// with its value, in table order) and is checked against the documentation by a test.
//
// A key absent from the file keeps the value of the struct as given to read(), normally its
// default member value; a required key must be present. Sections (nested maps) follow from the
// dotted names; a section holding a required key is itself required.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iterator>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/key_sections.hpp"
#include "config/key_values.hpp"
#include "config/yaml_reader.hpp"

// The field of the configuration struct that a key maps to, for both reading and writing:
// `ECOSIM_FIELD(kinematics.speed_min_mps)`.
#define ECOSIM_FIELD(member) \
  [](auto& config_) -> auto& { return config_.member; }

namespace ecosim {

template <class C>
struct ConfigKey : KeyInfo {
  // Reads the key `leaf` of its section `s` into c; called only when the key is present.
  std::function<void(const YamlReader& s, std::string_view leaf, C& c)> read;
  // False leaves the key out of the resolved YAML (an optional path that is not set).
  std::function<bool(const C& c)> written = [](const C&) { return true; };
  std::function<void(YAML::Emitter& e, const C& c)> write;
};

template <class C>
class KeyTable {
 public:
  // A check across keys (or a default made from other keys), run after every key is read;
  // `root` gives the positions for its messages.
  using Check = std::function<void(const YamlReader& root, C& c)>;

  const std::vector<ConfigKey<C>>& keys() const { return keys_; }

  ConfigKey<C>& add(ConfigKey<C> key) { return keys_.emplace_back(std::move(key)); }
  void check(Check c) { checks_.push_back(std::move(c)); }

  // A finite number in [lo, hi].
  template <class F>
  ConfigKey<C>& number(std::string name, double lo, double hi, F field, std::string doc) {
    auto& k = add_key(std::move(name), number_type(lo, hi), std::move(doc));
    k.read = [=](const YamlReader& s, std::string_view leaf, C& c) {
      field(c) = s.number_in(leaf, lo, hi);
    };
    k.write = [=](YAML::Emitter& e, const C& c) { e << field(c); };
    return k;
  }

  // A whole number in [lo, hi], read as a 64-bit integer and stored in the field's type; written
  // in that type.
  template <class F>
  ConfigKey<C>& whole(std::string name, std::int64_t lo, std::int64_t hi, F field,
                      std::string doc) {
    auto& k = add_key(std::move(name), whole_type(lo, hi), std::move(doc));
    k.read = [=](const YamlReader& s, std::string_view leaf, C& c) {
      using T = std::remove_reference_t<decltype(field(c))>;
      field(c) = static_cast<T>(s.whole_number_in(leaf, lo, hi));
    };
    k.write = [=](YAML::Emitter& e, const C& c) { e << field(c); };
    return k;
  }

  // A range [lo, hi] within [min, max] (one number x means [x, x]) into two fields, written as a
  // flow sequence of two doubles. With `whole_of` ("cars") both ends must be whole numbers.
  template <class Lo, class Hi>
  ConfigKey<C>& range(std::string name, double min, double max, Lo lo_field, Hi hi_field,
                      std::string doc, std::string whole_of = {}) {
    auto& k = add_key(std::move(name), range_type(min, max, whole_of), std::move(doc));
    k.read = [=](const YamlReader& s, std::string_view leaf, C& c) {
      const auto [lo, hi] = read_range(s, leaf, min, max, whole_of);
      lo_field(c) = static_cast<std::remove_reference_t<decltype(lo_field(c))>>(lo);
      hi_field(c) = static_cast<std::remove_reference_t<decltype(hi_field(c))>>(hi);
    };
    k.write = [=](YAML::Emitter& e, const C& c) {
      e << YAML::Flow << YAML::BeginSeq << static_cast<double>(lo_field(c))
        << static_cast<double>(hi_field(c)) << YAML::EndSeq;
    };
    return k;
  }

  // A non-empty string.
  template <class F>
  ConfigKey<C>& string(std::string name, F field, std::string doc) {
    auto& k = add_key(std::move(name), "a string", std::move(doc));
    k.read = [=](const YamlReader& s, std::string_view leaf, C& c) { field(c) = s.string(leaf); };
    k.write = [=](YAML::Emitter& e, const C& c) { e << field(c); };
    return k;
  }

  // One of the names, each standing for a value of the field's type (an enum).
  template <class E, class F>
  ConfigKey<C>& choice(std::string name, std::vector<std::pair<std::string, E>> choices, F field,
                       std::string doc) {
    std::vector<std::string> names;
    for (const auto& ch : choices) names.push_back(ch.first);
    auto& k = add_key(std::move(name), choice_type(names), std::move(doc));
    k.read = [=](const YamlReader& s, std::string_view leaf, C& c) {
      field(c) = choices[read_choice(s, leaf, names)].second;
    };
    k.write = [=](YAML::Emitter& e, const C& c) {
      for (const auto& ch : choices) {
        if (ch.second == field(c)) e << ch.first;
      }
    };
    return k;
  }

  // A file path, relative to the YAML file's directory; an empty path is left out when written.
  template <class F>
  ConfigKey<C>& path(std::string name, F field, std::string doc) {
    auto& k = add_key(std::move(name), "a file path", std::move(doc));
    k.read = [=](const YamlReader& s, std::string_view leaf, C& c) {
      field(c) = s.file_path(leaf);
    };
    k.written = [=](const C& c) { return !field(c).empty(); };
    k.write = [=](YAML::Emitter& e, const C& c) { e << field(c).string(); };
    return k;
  }

  // A map of shares in [0, 1], one per name, that sum to 1 (into an array of doubles): all of
  // the names or none (an empty map keeps the default).
  template <class F>
  ConfigKey<C>& shares(std::string name, std::vector<std::string> names, F field, std::string doc) {
    auto& k = add_key(std::move(name), shares_type(names), std::move(doc));
    k.read = [=](const YamlReader& s, std::string_view leaf, C& c) {
      const std::vector<double> v = read_shares(s, leaf, names);
      if (!v.empty()) std::copy(v.begin(), v.end(), std::begin(field(c)));
    };
    k.write = [=](YAML::Emitter& e, const C& c) {
      e << YAML::BeginMap;
      for (std::size_t i = 0; i < names.size(); ++i) {
        e << YAML::Key << names[i] << YAML::Value << std::begin(field(c))[i];
      }
      e << YAML::EndMap;
    };
    return k;
  }

  // A key read and written by functions of its own (a structured value, or one read with a
  // fallback); `read` is called only when the key is present.
  ConfigKey<C>& custom(std::string name, std::string type, std::string doc,
                       std::function<void(const YamlReader& s, std::string_view leaf, C& c)> read,
                       std::function<void(YAML::Emitter& e, const C& c)> write) {
    auto& k = add_key(std::move(name), std::move(type), std::move(doc));
    k.read = std::move(read);
    k.write = std::move(write);
    return k;
  }

  // Every key and check of `inner`, a table of the member `member(c)` of C, in its order.
  template <class Inner, class M>
  void include(const KeyTable<Inner>& inner, M member) {
    for (const ConfigKey<Inner>& ik : inner.keys()) {
      ConfigKey<C> k;
      static_cast<KeyInfo&>(k) = ik;
      k.read = [r = ik.read, member](const YamlReader& s, std::string_view leaf, C& c) {
        r(s, leaf, member(c));
      };
      k.written = [w = ik.written, member](const C& c) { return w(member(c)); };
      k.write = [w = ik.write, member](YAML::Emitter& e, const C& c) { w(e, member(c)); };
      keys_.push_back(std::move(k));
    }
    for (const auto& ch : inner.checks()) {
      checks_.push_back([ch, member](const YamlReader& root, C& c) { ch(root, member(c)); });
    }
  }

  const std::vector<Check>& checks() const { return checks_; }

  // Reads `root` into c: unknown keys first, then every key, then the checks.
  void read(const YamlReader& root, C& c) const {
    const KeySections sections(infos());
    sections.check_known(root);
    for (const ConfigKey<C>& k : keys_) {
      const KeyName n = split_key_name(k.name);
      const YamlReader s = sections.open(root, n.section);
      if (s.has(n.leaf)) {
        k.read(s, n.leaf, c);
      } else if (k.required) {
        s.fail(n.leaf, k.type, "no such key");
      }
    }
    for (const Check& ch : checks_) ch(root, c);
  }

  // Every key (but unset optional paths, and those named in `leave_out`) with its value, as
  // YAML, nested maps in table order.
  std::string yaml(const C& c, const std::vector<std::string>& leave_out = {}) const {
    YamlMapWriter w;
    for (const ConfigKey<C>& k : keys_) {
      if (!k.written(c)) continue;
      if (std::find(leave_out.begin(), leave_out.end(), k.name) != leave_out.end()) continue;
      k.write(w.key(k.name), c);
    }
    return w.finish();
  }

 private:
  ConfigKey<C>& add_key(std::string name, std::string type, std::string doc) {
    ConfigKey<C> k;
    k.name = std::move(name);
    k.type = std::move(type);
    k.doc = std::move(doc);
    return add(std::move(k));
  }
  std::vector<const KeyInfo*> infos() const {
    std::vector<const KeyInfo*> v;
    for (const auto& k : keys_) v.push_back(&k);
    return v;
  }

  std::vector<ConfigKey<C>> keys_;
  std::vector<Check> checks_;
};

}  // namespace ecosim
