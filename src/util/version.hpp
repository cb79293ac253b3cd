#pragma once
#include <string_view>

namespace ecosim {
std::string_view version();       // project version from CMakeLists.txt
std::string_view git_revision();  // `git describe --always --dirty` at build time, or "unknown"
}  // namespace ecosim
