#include "config/vehicle_file.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "config/yaml_reader.hpp"
#include "powertrain/map_loading.hpp"
#include "powertrain/step_motion.hpp"
#include "util/csv_table.hpp"
#include "util/data_dir.hpp"
#include "util/errors.hpp"
#include "util/number_text.hpp"
#include "util/text_file.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

// The most electric power the motor can ask for: T w / eta over the envelope, at the maps' grid
// points (every MG speed of either map, every torque of the efficiency map up to T_mgMax, and
// T_mgMax itself).
double peak_motor_power_w(const BevParams& p) {
  std::vector<double> rpms(p.motor_max_torque_nm.x().begin(), p.motor_max_torque_nm.x().end());
  rpms.insert(rpms.end(), p.motor_efficiency.x().begin(), p.motor_efficiency.x().end());
  double peak = 0;
  for (const double rpm : rpms) {
    const double t_max = p.motor_max_torque_nm(rpm).value;
    const double w = rpm / kRadPerSecToRpm;
    std::vector<double> torques = {t_max};
    for (const double t : p.motor_efficiency.y()) {
      if (t > 0 && t < t_max) torques.push_back(t);
    }
    for (const double t : torques) {
      peak = std::max(peak, t * w / p.motor_efficiency(rpm, t).value);
    }
  }
  return peak;
}

// Reads the CSV named by `key`, recording it among the vehicle's input files.
CsvTable read_map(const YamlReader& y, std::string_view key, VehicleFile& out) {
  const auto path = y.file_path(key);
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const InputError& e) {
    throw InputError(y.where(key) + ": expected a readable CSV file, found: " + e.what());
  }
  out.files.push_back({"map:" + y.dotted(key), path, text});
  return CsvTable::parse(text, path.string());
}

void check_values(const Eigen::VectorXd& v, double lo, double hi, const std::string& what,
                  const CsvTable& csv) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!(v[i] >= lo && v[i] <= hi)) {
      throw InputError(csv.where(static_cast<std::size_t>(i)) + ": " + what +
                       ": expected a value in [" + number_text(lo) + ", " + number_text(hi) +
                       "], found " + number_text(v[i]));
    }
  }
}

void read_road_load(const YamlReader& y, BevParams& p) {
  const YamlReader road = y.child("road_load");
  road.expect_keys({"a_n", "b_n_per_mps", "c_n_per_mps2"});
  p.road_load_a_n = road.number_in("a_n", 0, 1e6);
  p.road_load_b_n_per_mps = road.number_in("b_n_per_mps", -1e6, 1e6);
  p.road_load_c_n_per_mps2 = road.number_in("c_n_per_mps2", 0, 1e6);
}

void read_motor(const YamlReader& y, VehicleFile& out) {
  BevParams& p = out.params;
  const YamlReader motor = y.child("motor");
  motor.expect_keys(
      {"max_torque_map", "efficiency_map", "regen_torque_max_nm", "regen_power_max_w"});
  {
    const CsvTable csv = read_map(motor, "max_torque_map", out);
    p.motor_max_torque_nm = table1d_from_csv(csv, "speed_rpm", "max_torque_nm");
    check_values(p.motor_max_torque_nm.y(), 0, 1e6, "max_torque_nm", csv);
  }
  {
    const CsvTable csv = read_map(motor, "efficiency_map", out);
    p.motor_efficiency = table2d_from_csv(csv, "speed_rpm", "torque_nm", "efficiency");
    const Eigen::MatrixXd& e = p.motor_efficiency.values();
    const Eigen::VectorXd flat = Eigen::Map<const Eigen::VectorXd>(e.data(), e.size());
    // Grid order in the file is row-major (x then y); Eigen's storage is column-major, so report
    // the first bad value by searching the file's rows instead of the matrix.
    if (!(flat.minCoeff() > 0 && flat.maxCoeff() <= 1)) {
      const auto col = csv.column("efficiency");
      for (std::size_t r = 0; r < csv.rows(); ++r) {
        const double v = csv.at(r, col);
        if (!(v > 0 && v <= 1)) {
          throw InputError(csv.where(r) + ": efficiency: expected a value in (0, 1], found " +
                           number_text(v));
        }
      }
    }
  }
  p.regen_torque_max_nm = motor.positive_number("regen_torque_max_nm");
  p.regen_power_max_w = motor.positive_number("regen_power_max_w");
}

void read_brake_and_regen(const YamlReader& y, VehicleFile& out) {
  BevParams& p = out.params;
  const YamlReader brake = y.child("brake");
  brake.expect_keys({"max_wheel_torque_nm"});
  p.brake_torque_max_nm = brake.positive_number("max_wheel_torque_nm");

  const YamlReader regen = y.child("regen");
  regen.expect_keys({"speed_fraction_map", "soc_derate_start_pct", "soc_derate_end_pct"});
  {
    const CsvTable csv = read_map(regen, "speed_fraction_map", out);
    p.regen_fraction = table1d_from_csv(csv, "speed_mps", "regen_fraction");
    check_values(p.regen_fraction.y(), 0, 1, "regen_fraction", csv);
  }
  p.regen_soc_derate_start_pct = regen.number_in_or("soc_derate_start_pct", 0, 100, 90);
  p.regen_soc_derate_end_pct = regen.number_in_or("soc_derate_end_pct", 0, 100, 98);
  if (!(p.regen_soc_derate_end_pct > p.regen_soc_derate_start_pct)) {
    regen.fail(
        "soc_derate_end_pct",
        "a value above soc_derate_start_pct (" + number_text(p.regen_soc_derate_start_pct) + ")",
        number_text(p.regen_soc_derate_end_pct));
  }
}

// The battery section; returns its reader, which names the keys of the feasibility check.
YamlReader read_battery(const YamlReader& y, VehicleFile& out) {
  BevParams& p = out.params;
  YamlReader batt = y.child("battery");
  batt.expect_keys({"cells_series", "cells_parallel", "cell_capacity_ah", "cell_ocv_map",
                    "cell_resistance_ohm"});
  p.cells_series = static_cast<int>(batt.whole_number_in("cells_series", 1, kMaxCount));
  p.cells_parallel = static_cast<int>(batt.whole_number_in("cells_parallel", 1, kMaxCount));
  p.cell_capacity_ah = batt.positive_number("cell_capacity_ah");
  p.cell_resistance_ohm = batt.number_in("cell_resistance_ohm", 0, 10);
  const CsvTable csv = read_map(batt, "cell_ocv_map", out);
  Table1D raw = table1d_from_csv(csv, "soc", "ocv_v");
  // A fraction, not percent (docs/vehicle-file.md): a map in percent would run with every
  // SOC below its second point and no diagnostic (issue 19 F).
  check_values(raw.x(), 0, 1, "soc", csv);
  check_values(raw.y(), 1e-3, 100, "ocv_v", csv);
  // The datasheet curve dips slightly above 90 % SOC; the model wants a monotone curve
  // (spec section 8), so take the running maximum.
  Eigen::VectorXd ocv = raw.y();
  out.ocv_points_made_monotone = make_non_decreasing(ocv);
  p.cell_ocv_v = Table1D(raw.x(), ocv, raw.name());
  return batt;
}

// A pack that cannot deliver the motor's peak power leaves eq 1.13 without a solution: the run
// stopped mid-episode with "negative discriminant" and no file named (issue 33 L). The pack's
// most power, (Ns V_oc)^2 / (4 Ns/Np R), at its lowest OCV, must cover it before any work.
void check_pack_feeds_motor(const BevParams& p, const YamlReader& batt) {
  const double v_oc = p.cell_ocv_v.y().minCoeff();
  const double pack_r =
      p.cells_series / static_cast<double>(p.cells_parallel) * p.cell_resistance_ohm;
  const double pack_max_w = pack_r > 0
                                ? (p.cells_series * v_oc) * (p.cells_series * v_oc) / (4 * pack_r)
                                : std::numeric_limits<double>::infinity();
  const double motor_peak_w = peak_motor_power_w(p);
  if (pack_max_w < motor_peak_w) {
    batt.fail("cells_series",
              "a pack that can deliver the motor's peak electric power, " +
                  number_text(motor_peak_w / 1000) + " kW (eq 1.13 at the lowest OCV of " +
                  number_text(v_oc) + " V per cell)",
              "at most " + number_text(pack_max_w / 1000) + " kW with cells_series " +
                  std::to_string(p.cells_series) + ", cells_parallel " +
                  std::to_string(p.cells_parallel) + " and cell_resistance_ohm " +
                  number_text(p.cell_resistance_ohm));
  }
}

}  // namespace

std::filesystem::path default_vehicle_path() { return data_dir() / "vehicles/leaf40/vehicle.yaml"; }

VehicleFile load_vehicle_file(const std::filesystem::path& path) {
  VehicleFile out;
  out.path = path;
  const std::string text = read_text_file(path);
  out.files.push_back({"vehicle", path, text});
  const YamlReader y = YamlReader::load_text(text, path.string());
  y.expect_keys({"name", "description", "mass_kg", "road_load", "wheel_radius_m",
                 "final_drive_ratio", "driveline_efficiency", "motor", "brake", "regen",
                 "battery"});
  BevParams& p = out.params;
  p.name = y.string("name");
  p.mass_kg = y.positive_number("mass_kg");
  p.wheel_radius_m = y.positive_number("wheel_radius_m");
  p.final_drive_ratio = y.positive_number("final_drive_ratio");
  p.driveline_efficiency = y.number_in_or("driveline_efficiency", 0.01, 1.0, 1.0);
  read_road_load(y, p);
  read_motor(y, out);
  read_brake_and_regen(y, out);
  const YamlReader batt = read_battery(y, out);
  check_pack_feeds_motor(p, batt);
  return out;
}

}  // namespace ecosim
