#include "util/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "util/errors.hpp"
#include "util/file_kind.hpp"

namespace ecosim {

std::string read_text_file(const std::filesystem::path& path) {
  require_regular_if_exists(path, "");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string() + ": cannot open file: " + std::strerror(errno));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": read error");
  return buffer.str();
}

}  // namespace ecosim
