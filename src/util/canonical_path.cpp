#include "util/canonical_path.hpp"

#include <system_error>

namespace ecosim {

std::filesystem::path canonical_path(const std::filesystem::path& p) {
  if (p.empty()) return p;
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(p, ec);
  if (ec) return p.lexically_normal();
  // weakly_canonical fails on a component it may not read (a directory without search
  // permission); the lexical form is then the best spelling there is, and opening the file will
  // report the reason.
  std::filesystem::path c = std::filesystem::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : c;
}

}  // namespace ecosim
