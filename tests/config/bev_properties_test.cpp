// Properties of the powertrain on the shipped Leaf-40-like vehicle.
#include <gtest/gtest.h>

#include <random>

#include "config/vehicle_file.hpp"
#include "powertrain/cycle_simulation.hpp"

namespace ecosim {
namespace {

const BevParams& leaf() {
  static const VehicleFile v = load_vehicle_file(default_vehicle_path());
  return v.params;
}

DriveCycle constant_speed(double v, int seconds) {
  DriveCycle c;
  c.name = "constant";
  for (int t = 0; t <= seconds; ++t) {
    c.time_s.push_back(t);
    c.speed_mps.push_back(v);
  }
  return c;
}

TEST(BevProperties, ZeroSpeedGivesZeroTraction) {
  BevState s;
  PowertrainDiagnostics d;
  const auto r = bev_step(leaf(), s, 0.0, 0.0, 1.0, d);
  EXPECT_EQ(r.wheel_torque_nm, 0.0);
  EXPECT_EQ(r.mg_torque_nm, 0.0);
  EXPECT_EQ(r.mg_power_w, 0.0);
  EXPECT_EQ(r.battery_current_a, 0.0);
  EXPECT_EQ(s.soc_pct, 90.0);
  EXPECT_EQ(s.energy_j, 0.0);
}

// Random speed traces that start and end at rest: whatever the regeneration, the losses make the
// net battery energy positive.
TEST(BevProperties, CyclesFromRestToRestUsePositiveEnergy) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> accel(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    DriveCycle c;
    c.name = "random";
    double v = 0.0;
    const int n = 100 + trial * 10;
    for (int t = 0; t <= n; ++t) {
      c.time_s.push_back(t);
      c.speed_mps.push_back(v);
      // Bring the car to rest over the final seconds, at most 3 m/s^2.
      const double remaining = n - t - 1;
      v = std::clamp(v + accel(rng), 0.0, std::min(35.0, 3.0 * std::max(remaining, 0.0)));
    }
    ASSERT_EQ(c.speed_mps.back(), 0.0);
    const auto r = simulate_cycle(leaf(), c, 60.0);
    EXPECT_GT(r.final_state.energy_j, 0.0) << "trial " << trial;
    EXPECT_LT(r.final_state.soc_pct, 60.0) << "trial " << trial;
  }
}

TEST(BevProperties, AboveFifteenMetresPerSecondFasterCostsMorePerKm) {
  double previous = 0.0;
  for (double v = 15.0; v <= 36.0; v += 1.0) {
    const auto r = simulate_cycle(leaf(), constant_speed(v, 200), 70.0);
    const double e = *wh_per_km(r.final_state.distance_m, r.final_state.energy_j);
    EXPECT_GT(e, previous) << "at " << v << " m/s";
    previous = e;
  }
}

}  // namespace
}  // namespace ecosim
