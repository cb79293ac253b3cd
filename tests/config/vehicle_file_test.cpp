#include "config/vehicle_file.hpp"

#include <regex>

#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

// A copy of the shipped vehicle directory in a temp dir, so that tests can break one piece.
class VehicleCopy : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto src = default_vehicle_path().parent_path();
    for (const auto& e : std::filesystem::directory_iterator(src)) {
      std::filesystem::copy_file(e.path(), dir.path() / e.path().filename());
    }
    yaml = read_text_file(dir.path() / "vehicle.yaml");
  }
  // Replaces the first match of `pattern` in vehicle.yaml and returns its path.
  std::filesystem::path with(const std::string& pattern, const std::string& replacement) {
    const std::string changed = std::regex_replace(yaml, std::regex(pattern), replacement,
                                                   std::regex_constants::format_first_only);
    EXPECT_NE(changed, yaml) << "pattern not found: " << pattern;
    return dir.write("vehicle.yaml", changed);
  }
  test::TempDir dir;
  std::string yaml;
};

TEST_F(VehicleCopy, ShippedVehicleLoads) {
  const auto v = load_vehicle_file(dir.path() / "vehicle.yaml");
  EXPECT_EQ(v.params.name, "Leaf-40-like");
  EXPECT_DOUBLE_EQ(v.params.mass_kg, 1757.7);
  EXPECT_EQ(v.params.cells_series, 96);
  EXPECT_EQ(v.params.motor_efficiency.x().size(), 22);
  EXPECT_EQ(v.params.motor_efficiency.y().size(), 33);
  EXPECT_EQ(v.files.size(), 5u);             // the YAML and four maps
  EXPECT_EQ(v.ocv_points_made_monotone, 3);  // the three dips of the datasheet above 90 % SOC
}

TEST_F(VehicleCopy, UnknownKeyIsRejected) {
  EXPECT_THROW_MSG(load_vehicle_file(with("mass_kg:", "mass:")), InputError,
                   HasSubstr("vehicle.yaml:6:1: mass: expected one of the keys"));
}

TEST_F(VehicleCopy, WrongTypeIsRejected) {
  EXPECT_THROW_MSG(
      load_vehicle_file(with("cells_series: 96", "cells_series: many")), InputError,
      HasSubstr("battery.cells_series: expected a whole number in [1, 2147483647], found 'many'"));
}

TEST_F(VehicleCopy, MalformedYamlIsRejected) {
  EXPECT_THROW_MSG(load_vehicle_file(with("road_load:", "road_load: [")), InputError,
                   HasSubstr("vehicle.yaml:"));
}

TEST_F(VehicleCopy, MissingMapFileNamesTheKey) {
  EXPECT_THROW_MSG(load_vehicle_file(with("motor_leaf40_envelope.csv", "nothere.csv")), InputError,
                   HasSubstr("motor.max_torque_map: expected a readable CSV file"));
}

TEST_F(VehicleCopy, BadMapNamesTheFileAndRow) {
  dir.write("motor_leaf40_envelope.csv", "speed_rpm,max_torque_nm\n0,320\n250,320\n250,300\n");
  EXPECT_THROW_MSG(
      load_vehicle_file(dir.path() / "vehicle.yaml"), InputError,
      HasSubstr("motor_leaf40_envelope.csv:4: column 'speed_rpm': expected strictly increasing"));
  dir.write("motor_leaf40_envelope.csv", "speed_rpm,torque\n0,320\n250,320\n");
  EXPECT_THROW_MSG(load_vehicle_file(dir.path() / "vehicle.yaml"), InputError,
                   HasSubstr("motor_leaf40_envelope.csv:1: missing column 'max_torque_nm'"));
}

TEST_F(VehicleCopy, EfficiencyOutsideZeroOneIsRejected) {
  std::string eff = read_text_file(dir.path() / "motor_leaf40_eff_fastsim.csv");
  eff.replace(eff.find("0,-300,0.8400"), 13, "0,-300,1.8400");
  dir.write("motor_leaf40_eff_fastsim.csv", eff);
  EXPECT_THROW_MSG(
      load_vehicle_file(dir.path() / "vehicle.yaml"), InputError,
      HasSubstr(
          "motor_leaf40_eff_fastsim.csv:3: efficiency: expected a value in (0, 1], found 1.84"));
}

// Issue 19 F: the OCV map's SOC is a fraction; a map written in percent is refused, naming the row.
TEST_F(VehicleCopy, OcvMapInPercentIsRejected) {
  const std::string ocv = "battery_cell_ocv_ptbs_datasheet.csv";
  dir.write(ocv, "soc,ocv_v\n0,3.0\n50,3.7\n100,4.1\n");
  EXPECT_THROW_MSG(load_vehicle_file(dir.path() / "vehicle.yaml"), InputError,
                   HasSubstr(ocv + ":3: soc: expected a value in [0, 1], found 50"));
}

// Issue 33 L: a pack too small for the motor ran until eq 1.13 had no solution, then stopped
// mid-episode naming no file. It is refused at load, naming the key and both powers.
TEST_F(VehicleCopy, APackThatCannotFeedTheMotorIsRefusedAtLoad) {
  EXPECT_THROW_MSG(load_vehicle_file(with("cells_series: 96", "cells_series: 1")), InputError,
                   HasSubstr("battery.cells_series: expected a pack that can deliver the motor's "
                             "peak electric power, 118.28"));
  EXPECT_THROW_MSG(load_vehicle_file(dir.path() / "vehicle.yaml"), InputError,
                   HasSubstr("found at most 2.45 kW with cells_series 1, cells_parallel 2"));
}

}  // namespace
}  // namespace ecosim
