#pragma once
// Options that several commands share, declared once so that they read and check alike.
#include <CLI/CLI.hpp>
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
// --quiet: no progress or summary output.
void add_quiet_flag(CLI::App* cmd, bool& target);

}  // namespace ecosim
