#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace ecosim {

// Adds `ecosim report`; the returned callable runs it after parsing.
std::function<int()> add_report_command(CLI::App& app);

}  // namespace ecosim
