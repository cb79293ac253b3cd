#pragma once
// Feeds bytes to the vehicle file reader (src/config/vehicle_file): the YAML and the CSV maps it
// names, as a file set (fuzz/feed/file_set.hpp): vehicle.yaml, then "#@file NAME.csv" parts.
// Shared by fuzz/vehicle_file_fuzz.cpp and the regression test.
#include <string_view>

#include "config/vehicle_file.hpp"
#include "fuzz/feed/file_set.hpp"
#include "util/errors.hpp"

namespace ecosim::fuzz {

// True if the reader accepted the input; ecosim::Error is a rejection, anything else a finding.
inline bool feed_vehicle_file(std::string_view bytes) {
  const auto path = write_file_set(bytes, "vehicle.yaml");
  if (path.empty()) return false;
  try {
    const VehicleFile v = load_vehicle_file(path);
    // A loaded vehicle's maps must answer every lookup (they never return NaN, lookup_table.hpp).
    (void)v.params.motor_efficiency(1000.0, 100.0);
    (void)v.params.motor_max_torque_nm(1000.0);
    (void)v.params.regen_fraction(10.0);
    (void)v.params.cell_ocv_v(0.5);
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace ecosim::fuzz
