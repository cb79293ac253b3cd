#include "plan/run_record.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "util/binary_io.hpp"

namespace ecosim {

namespace {
constexpr std::pair<RunKind, const char*> kRunKinds[] = {{RunKind::Cycle, "cycle"},
                                                         {RunKind::Run, "run"},
                                                         {RunKind::Train, "train"},
                                                         {RunKind::Eval, "eval"},
                                                         {RunKind::Python, "python"}};
}  // namespace

const char* run_kind_text(RunKind kind) {
  for (const auto& [k, text] : kRunKinds) {
    if (k == kind) return text;
  }
  return "?";
}

std::optional<RunKind> parse_run_kind(std::string_view text) {
  for (const auto& [k, name] : kRunKinds) {
    if (text == name) return k;
  }
  return std::nullopt;
}

std::string input_fingerprints(const std::vector<InputFile>& files,
                               const std::vector<std::string>& skip) {
  std::string out = "# inputs (role, path, CRC-32 of the content)\n";
  for (const auto& f : files) {
    if (std::find(skip.begin(), skip.end(), f.role) != skip.end()) continue;
    char crc[16];
    std::snprintf(crc, sizeof crc, "%08x", crc32_of(f.content.data(), f.content.size()));
    out += "# " + f.role + " " + f.path.string() + " " + crc + "\n";
  }
  return out;
}

std::vector<NamedFile> named_inputs(const std::vector<InputFile>& files) {
  std::vector<NamedFile> out;
  out.reserve(files.size());
  for (const InputFile& f : files) out.push_back({"input " + f.role, f.path});
  return out;
}

}  // namespace ecosim
