#pragma once
#include <filesystem>

namespace ecosim {

// Directory holding the shipped vehicles and drive cycles: $ECOSIM_DATA_DIR if set, else the
// source tree's data/ directory recorded at build time.
std::filesystem::path data_dir();
// Directory holding the Python tools (tools/report): $ECOSIM_TOOLS_DIR if set, else the source
// tree's tools/ directory recorded at build time.
std::filesystem::path tools_dir();

}  // namespace ecosim
