#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace ecosim {

// Adds `ecosim episodes`; the returned callable runs it after parsing.
std::function<int()> add_episodes_command(CLI::App& app);

}  // namespace ecosim
