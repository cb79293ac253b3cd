#include "util/distinct_files.hpp"

#include "util/canonical_path.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"

namespace ecosim {
namespace {

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  if (canonical_path(a) == canonical_path(b)) return true;
  std::error_code ec;
  const bool eq = std::filesystem::equivalent(a, b, ec);  // false with ec when one is missing
  return !ec && eq;
}

[[noreturn]] void refuse(const NamedFile& out, const NamedFile& other, const char* what) {
  throw InputError(out.key + " (" + out.path.string() + ") and " + other.key + " (" +
                   other.path.string() + ") are the same file: expected every output to be a " +
                   "file of its own, not " + what + "; nothing was done");
}

}  // namespace

void check_outputs_distinct(const std::vector<NamedFile>& outputs,
                            const std::vector<NamedFile>& inputs) {
  // Only regular files are read or written: a FIFO would block, a device never end.
  for (const std::vector<NamedFile>* files : {&outputs, &inputs}) {
    for (const NamedFile& f : *files) {
      if (!f.path.empty()) require_regular_if_exists(f.path, f.key);
    }
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].path.empty()) continue;
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      if (!outputs[j].path.empty() && same_file(outputs[i].path, outputs[j].path)) {
        refuse(outputs[i], outputs[j], "another output");
      }
    }
    for (const NamedFile& in : inputs) {
      if (!in.path.empty() && same_file(outputs[i].path, in.path)) {
        refuse(outputs[i], in, "an input");
      }
    }
  }
}

}  // namespace ecosim
