#pragma once
// Provenance: a file a run or a training read, kept with its content (or a digest of it) so that
// the results say exactly what went in (table `run_files`, the run identity).
#include <filesystem>
#include <string>

namespace ecosim {

struct InputFile {
  std::string role;  // "vehicle", "map:motor.max_torque_map", ...
  std::filesystem::path path;
  std::string content;
};

}  // namespace ecosim
