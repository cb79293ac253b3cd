#pragma once
// Options that several commands share, declared once so that they read and check alike.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace ecosim {

// A subcommand with its one-line description and the paragraph shown under its options.
CLI::App* add_command(CLI::App& app, const std::string& name, const std::string& description,
                      const std::string& footer);
// A required positional argument naming an existing file.
void add_input_file(CLI::App* cmd, const std::string& name, std::string& target,
                    const std::string& what);
// --episodes N (N > 0), overriding the configuration's `episodes`.
void add_episodes_option(CLI::App* cmd, std::optional<int>& target, const std::string& what);
// A whole-number option in [lo, hi]. Anything else (a fraction, trailing text, a value out of
// range, even one beyond 64 bits) is an error naming the option, the range and the value as
// typed: integers never wrap.
void add_whole_option(CLI::App* cmd, const std::string& name, int& target, std::int64_t lo,
                      std::int64_t hi, const std::string& what);
void add_whole_option(CLI::App* cmd, const std::string& name, std::optional<int>& target,
                      std::int64_t lo, std::int64_t hi, const std::string& what);
void add_whole_option(CLI::App* cmd, const std::string& name, std::optional<std::int64_t>& target,
                      std::int64_t lo, std::int64_t hi, const std::string& what);
void add_whole_option(CLI::App* cmd, const std::string& name, std::int64_t& target, std::int64_t lo,
                      std::int64_t hi, const std::string& what);
void add_whole_option(CLI::App* cmd, const std::string& name, std::optional<std::uint64_t>& target,
                      std::int64_t lo, std::int64_t hi, const std::string& what);
// A finite number option in [lo, hi] (nan, inf and trailing text are errors).
void add_number_option(CLI::App* cmd, const std::string& name, double& target, double lo, double hi,
                       const std::string& what);
// --quiet: no progress or summary output.
void add_quiet_flag(CLI::App* cmd, bool& target);

}  // namespace ecosim
