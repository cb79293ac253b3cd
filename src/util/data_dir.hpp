#pragma once
#include <filesystem>

namespace ecosim {

// Directory holding the shipped vehicles and drive cycles: $ECOSIM_DATA_DIR if set, else the
// source tree's data/ directory recorded at build time.
std::filesystem::path data_dir();

}  // namespace ecosim
