#pragma once
// The vehicle file: a YAML description of a BEV and the CSV maps it names (see
// docs/vehicle-file.md). Loading validates everything before any simulation runs.
#include <filesystem>
#include <string>
#include <vector>

#include "powertrain/bev_params.hpp"
#include "util/input_file.hpp"

namespace ecosim {

struct VehicleFile {
  BevParams params;
  std::filesystem::path path;
  std::vector<InputFile> files;  // the YAML first, then every map it names, with their contents
  int ocv_points_made_monotone = 0;
};

VehicleFile load_vehicle_file(const std::filesystem::path& path);

// The shipped default vehicle (data/vehicles/leaf40/vehicle.yaml).
std::filesystem::path default_vehicle_path();

}  // namespace ecosim
