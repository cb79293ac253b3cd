#pragma once
// Scratch files for the fuzz feeds of readers that take a path: one directory per process (under
// $TMPDIR, so that tools/fuzz.sh can keep and remove them), created once, the input written into
// it on every call.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ecosim::fuzz {

inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("ecosim-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Removes what an earlier input left, so that every input is read alone (a map named by the last
// vehicle file must not be found by this one).
inline void clear_scratch_dir() {
  for (const auto& entry : std::filesystem::directory_iterator(scratch_dir()))
    std::filesystem::remove_all(entry.path());
}

inline std::filesystem::path write_scratch_file(const std::string& name, std::string_view bytes) {
  const auto path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  // Not an outcome of the reader: the harness itself could not run.
  if (!out) throw std::logic_error("fuzz: cannot write the scratch file " + path.string());
  return path;
}

}  // namespace ecosim::fuzz
