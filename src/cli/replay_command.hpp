#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace ecosim {

// Adds `ecosim replay`; the returned callable runs it after parsing.
std::function<int()> add_replay_command(CLI::App& app);

}  // namespace ecosim
