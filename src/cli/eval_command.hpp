#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace ecosim {

// Adds `ecosim eval`; the returned callable runs it after parsing.
std::function<int()> add_eval_command(CLI::App& app, const std::string& command_line);

}  // namespace ecosim
