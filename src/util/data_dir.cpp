#include "util/data_dir.hpp"

#include <cstdlib>

namespace ecosim {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("ECOSIM_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return ECOSIM_SOURCE_DATA_DIR;
}

std::filesystem::path tools_dir() {
  if (const char* env = std::getenv("ECOSIM_TOOLS_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return ECOSIM_SOURCE_TOOLS_DIR;
}

}  // namespace ecosim
