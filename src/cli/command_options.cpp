#include "cli/command_options.hpp"

#include <cmath>
#include <cstdlib>
#include <functional>

#include "util/number_text.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

// Shown in messages as typed, cut short: a 300-digit value is not worth repeating.
std::string shown(const std::string& text) {
  return "'" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "'";
}

}  // namespace

void detail::add_whole_option(CLI::App* cmd, const std::string& name, std::int64_t lo,
                              std::int64_t hi, const std::string& what,
                              std::function<void(std::int64_t)> set) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  cmd->add_option_function<std::string>(
         name,
         [name, lo, hi, range, set](const std::string& text) {
           const auto v = parse_whole_number(text);
           if (!v || *v < lo || *v > hi) {
             throw CLI::ValidationError(
                 name, "expected a whole number in " + range + ", found " + shown(text));
           }
           set(*v);
         },
         what)
      ->type_name("INT in " + range);
}

void add_number_option(CLI::App* cmd, const std::string& name, double& target, double lo, double hi,
                       const std::string& what) {
  const std::string range = "[" + number_text(lo) + ", " + number_text(hi) + "]";
  cmd->add_option_function<std::string>(
         name,
         [name, lo, hi, range, &target](const std::string& text) {
           char* end = nullptr;
           const double v = std::strtod(text.c_str(), &end);
           if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
             throw CLI::ValidationError(name,
                                        "expected a number in " + range + ", found " + shown(text));
           }
           target = v;
         },
         what)
      ->type_name("NUMBER in " + range);
}

CLI::App* add_command(CLI::App& app, const std::string& name, const std::string& description,
                      const std::string& footer) {
  CLI::App* cmd = app.add_subcommand(name, description);
  if (!footer.empty()) cmd->footer(footer);
  return cmd;
}

void add_input_file(CLI::App* cmd, const std::string& name, std::string& target,
                    const std::string& what) {
  cmd->add_option(name, target, what)->required()->check(CLI::ExistingFile);
}

void add_episodes_option(CLI::App* cmd, std::optional<int>& target, const std::string& what) {
  add_whole_option(cmd, "--episodes", target, 1, kMaxCount, what);
}

void add_set_option(CLI::App* cmd, std::vector<std::string>& target) {
  cmd->add_option("--set", target,
                  "KEY=VALUE: a key of the configuration file set from the command line, in YAML "
                  "(e.g. --set seed=7 --set 'training.learner={epsilon: 0.2}'); repeatable; "
                  "relative paths are relative to the file")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

void add_quiet_flag(CLI::App* cmd, bool& target) {
  cmd->add_flag("--quiet", target, "No progress or summary output");
}

}  // namespace ecosim
