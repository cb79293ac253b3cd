#include "util/file_kind.hpp"

#include "util/errors.hpp"

namespace ecosim {
namespace {

const char* kind_name(std::filesystem::file_type t) {
  using std::filesystem::file_type;
  switch (t) {
    case file_type::directory:
      return "a directory";
    case file_type::fifo:
      return "a FIFO (named pipe)";
    case file_type::character:
      return "a character device";
    case file_type::block:
      return "a block device";
    case file_type::socket:
      return "a socket";
    default:
      return "a file that is not a regular file";
  }
}

std::filesystem::file_status status_of(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status s = std::filesystem::status(path, ec);
  // A missing file (or a dangling symlink) is "not found", not an error here.
  if (ec && s.type() != std::filesystem::file_type::not_found) {
    throw InputError(path.string() + ": cannot read what this path names: " + ec.message());
  }
  return s;
}

}  // namespace

bool file_exists(const std::filesystem::path& path) {
  const std::filesystem::file_type t = status_of(path).type();
  return t != std::filesystem::file_type::not_found && t != std::filesystem::file_type::none;
}

void require_regular_if_exists(const std::filesystem::path& path, const std::string& what) {
  const std::filesystem::file_type t = status_of(path).type();
  if (t == std::filesystem::file_type::not_found || t == std::filesystem::file_type::none ||
      t == std::filesystem::file_type::regular) {
    return;
  }
  throw InputError(path.string() + ": expected a regular file" +
                   (what.empty() ? std::string() : " (" + what + ")") + ", found " + kind_name(t) +
                   "; nothing was read or written");
}

}  // namespace ecosim
