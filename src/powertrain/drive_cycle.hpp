#pragma once
// A drive cycle: speed samples at a constant time step, starting at t = 0.
#include <filesystem>
#include <string>
#include <vector>

#include "util/csv_table.hpp"

namespace ecosim {

struct DriveCycle {
  std::string name;  // file stem, e.g. "udds"
  double dt_s = 1.0;
  std::vector<double> time_s;
  std::vector<double> speed_mps;

  double duration_s() const { return time_s.empty() ? 0.0 : time_s.back() - time_s.front(); }
};

// From a CSV with columns time_s and speed_mps. Throws InputError naming the file and line for a
// duplicate time, a gap (a step different from the first), a time going backwards, a negative
// speed, or fewer than two samples.
DriveCycle drive_cycle_from_csv(const CsvTable& csv, const std::string& name);
DriveCycle read_drive_cycle(const std::filesystem::path& path);

}  // namespace ecosim
