#pragma once
#include <filesystem>

namespace ecosim {

// Directory holding the shipped vehicles and drive cycles: $ECOSIM_DATA_DIR if set, else the one
// given to set_data_dir, else the source tree's data/ directory recorded at build time.
std::filesystem::path data_dir();
// The installed Python package's own data/ (it ships a copy and sets it at import), so that the
// package does not depend on the source tree it was built from. Empty: the build-time directory.
void set_data_dir(const std::filesystem::path& dir);
// Directory holding the Python tools (tools/report): $ECOSIM_TOOLS_DIR if set, else the source
// tree's tools/ directory recorded at build time.
std::filesystem::path tools_dir();

}  // namespace ecosim
