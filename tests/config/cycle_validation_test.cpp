// Validation of the Leaf-40-like vehicle against EPA dynamometer results (spec section 8):
// battery (DC) energy = EPA wall (AC) energy x 0.88 charger efficiency.
#include <gtest/gtest.h>

#include "config/vehicle_file.hpp"
#include "powertrain/cycle_simulation.hpp"
#include "util/data_dir.hpp"

namespace ecosim {
namespace {

double cycle_wh_per_km(const std::string& name) {
  static const VehicleFile v = load_vehicle_file(default_vehicle_path());
  const DriveCycle c = read_drive_cycle(data_dir() / "cycles" / (name + ".csv"));
  const CycleResult r = simulate_cycle(v.params, c, 90.0);
  for (const auto& [key, count] : r.diagnostics.items()) {
    if (key != "steps") {
      EXPECT_EQ(count, 0) << name << ": " << key;
    }
  }
  return *wh_per_km(r.final_state.distance_m, r.final_state.energy_j);
}

TEST(CycleValidation, UddsWithinEightPercentOfEpa) {
  const double target = 105.0;  // Wh/km (AC 119.3)
  EXPECT_NEAR(cycle_wh_per_km("udds"), target, 0.08 * target);
}

TEST(CycleValidation, HwfetWithinEightPercentOfEpa) {
  const double target = 130.5;  // Wh/km (AC 148.3)
  EXPECT_NEAR(cycle_wh_per_km("hwfet"), target, 0.08 * target);
}

// No measured BEV value exists for US06: this pins the model's own result so that a change to the
// model or its data shows up. Update it deliberately (and say why in the commit) if the model
// changes.
TEST(CycleValidation, Us06RegressionValue) {
  EXPECT_NEAR(cycle_wh_per_km("us06"), 183.8272, 0.001);
}

}  // namespace
}  // namespace ecosim
