#include "util/data_dir.hpp"

#include <cstdlib>

namespace ecosim {
namespace {

std::filesystem::path& data_dir_set() {
  static std::filesystem::path dir;
  return dir;
}

}  // namespace

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("ECOSIM_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  if (!data_dir_set().empty()) return data_dir_set();
  return ECOSIM_SOURCE_DATA_DIR;
}

void set_data_dir(const std::filesystem::path& dir) { data_dir_set() = dir; }

std::filesystem::path tools_dir() {
  if (const char* env = std::getenv("ECOSIM_TOOLS_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return ECOSIM_SOURCE_TOOLS_DIR;
}

}  // namespace ecosim
