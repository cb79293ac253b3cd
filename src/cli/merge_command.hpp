#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace ecosim {

// Adds `ecosim merge`; the returned callable runs it after parsing.
std::function<int()> add_merge_command(CLI::App& app);

}  // namespace ecosim
