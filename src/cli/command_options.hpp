#pragma once
// Options that several commands share, declared once so that they read and check alike.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ecosim {

// A subcommand with its one-line description and the paragraph shown under its options.
CLI::App* add_command(CLI::App& app, const std::string& name, const std::string& description,
                      const std::string& footer);
// A required positional argument naming an existing file.
void add_input_file(CLI::App* cmd, const std::string& name, std::string& target,
                    const std::string& what);
// --episodes N (N > 0), overriding the configuration's `episodes`.
void add_episodes_option(CLI::App* cmd, std::optional<int>& target, const std::string& what);
namespace detail {
// `set(value)` once the option's text is a whole number in [lo, hi], else a CLI11 error naming
// the option, the range and the text.
void add_whole_option(CLI::App* cmd, const std::string& name, std::int64_t lo, std::int64_t hi,
                      const std::string& what, std::function<void(std::int64_t)> set);
template <class T>
struct OptionValue {
  using type = T;
};
template <class T>
struct OptionValue<std::optional<T>> {
  using type = T;
};
}  // namespace detail

// A whole-number option in [lo, hi] into `target` (an integer or an optional one). Anything else
// (a fraction, trailing text, a value out of range, even one beyond 64 bits) is an error naming
// the option, the range and the value as typed: integers never wrap.
template <class T>
void add_whole_option(CLI::App* cmd, const std::string& name, T& target, std::int64_t lo,
                      std::int64_t hi, const std::string& what) {
  using V = typename detail::OptionValue<T>::type;
  detail::add_whole_option(cmd, name, lo, hi, what,
                           [&target](std::int64_t v) { target = static_cast<V>(v); });
}
// A finite number option in [lo, hi] (nan, inf and trailing text are errors).
void add_number_option(CLI::App* cmd, const std::string& name, double& target, double lo, double hi,
                       const std::string& what);
// --quiet: no progress or summary output.
void add_quiet_flag(CLI::App* cmd, bool& target);
// --set KEY=VALUE (repeatable): any key of the configuration file, in YAML
// (docs/experiment-config.md).
void add_set_option(CLI::App* cmd, std::vector<std::string>& target);

}  // namespace ecosim
