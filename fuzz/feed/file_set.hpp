#pragma once
// Several files in one fuzz input, for readers that follow paths (the vehicle file and its CSV
// maps, a campaign and its experiment file). The input is the main file, then any number of parts,
// each introduced by a line
//   #@file NAME
// The marker is a YAML comment, so a shipped YAML file is a valid input as it is. NAME is kept to
// a plain file name in the scratch directory; a part with another name is dropped.
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzz/feed/scratch_files.hpp"

namespace ecosim::fuzz {

inline constexpr std::string_view kPartMarker = "\n#@file ";

inline bool plain_file_name(std::string_view name) {
  if (name.empty() || name.size() > 64 || name == "." || name == "..") return false;
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

// Paths in the files may point anywhere; a device or kernel file (/dev/zero, /dev/stdin,
// /proc/self/...) would make the reader wait or read forever, which says nothing about the reader.
// Such inputs are skipped; a path through YAML escapes ("\x2Fdev") still contains the word.
inline bool names_special_files(std::string_view input) {
  for (std::string_view word : {"dev", "proc", "sys"}) {
    if (input.find(word) != std::string_view::npos) return true;
  }
  return false;
}

// Writes the main file and every part into a cleared scratch directory; returns the main file's
// path, or an empty path when the input is skipped.
inline std::filesystem::path write_file_set(std::string_view input, const std::string& main_name) {
  if (names_special_files(input)) return {};
  clear_scratch_dir();
  auto next = input.find(kPartMarker);
  const auto path = write_scratch_file(main_name, input.substr(0, next));
  while (next != std::string_view::npos) {
    std::string_view rest = input.substr(next + kPartMarker.size());
    const auto eol = rest.find('\n');
    const std::string_view name = rest.substr(0, eol);
    const std::string_view body =
        eol == std::string_view::npos ? std::string_view{} : rest.substr(eol + 1);
    next = body.find(kPartMarker);
    const std::string_view bytes = body.substr(0, next);
    if (plain_file_name(name) && name != main_name) write_scratch_file(std::string(name), bytes);
    if (next != std::string_view::npos)
      next += static_cast<std::size_t>(body.data() - input.data());
  }
  return path;
}

}  // namespace ecosim::fuzz
