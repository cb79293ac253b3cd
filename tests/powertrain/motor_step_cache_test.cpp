// MotorStepCache reuses the motor side of a repeated step: its results must be bev_step's to the
// bit, through steady speeds, accelerations, braking near the SOC derate and a change of vehicle.
#include "powertrain/motor_step_cache.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/simple_vehicle.hpp"

namespace ecosim {
namespace {

void expect_same(const BevStepSignals& a, const BevStepSignals& b, int k) {
  EXPECT_EQ(a.mean_speed_mps, b.mean_speed_mps) << k;
  EXPECT_EQ(a.accel_mps2, b.accel_mps2) << k;
  EXPECT_EQ(a.mg_speed_radps, b.mg_speed_radps) << k;
  EXPECT_EQ(a.wheel_torque_nm, b.wheel_torque_nm) << k;
  EXPECT_EQ(a.mg_torque_nm, b.mg_torque_nm) << k;
  EXPECT_EQ(a.friction_brake_torque_nm, b.friction_brake_torque_nm) << k;
  EXPECT_EQ(a.mg_power_w, b.mg_power_w) << k;
  EXPECT_EQ(a.battery_current_a, b.battery_current_a) << k;
  EXPECT_EQ(a.battery_power_w, b.battery_power_w) << k;
  EXPECT_EQ(a.soc_pct, b.soc_pct) << k;
  EXPECT_EQ(a.energy_j, b.energy_j) << k;
  EXPECT_EQ(a.distance_m, b.distance_m) << k;
}

TEST(MotorStepCache, GivesBevStepsResultsToTheBit) {
  BevParams light = test::simple_vehicle();
  BevParams heavy = test::simple_vehicle();
  heavy.mass_kg *= 1.5;
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MotorStepCache cache;
  BevState cached, plain;
  cached.soc_pct = plain.soc_pct = 94;  // within the regeneration's derate
  PowertrainDiagnostics d_cached, d_plain;
  double v = 20;
  for (int k = 0; k < 5000; ++k) {
    const BevParams& p = (k / 500) % 2 ? heavy : light;
    const double r = u(rng);
    const double v1 = r < 0.7 ? v : r < 0.85 ? v + 2.5 * u(rng) : std::max(0.0, v - 4 * u(rng));
    const BevStepSignals a = cache.step(p, cached, v, v1, 1.0, d_cached);
    const BevStepSignals b = bev_step(p, plain, v, v1, 1.0, d_plain);
    expect_same(a, b, k);
    EXPECT_EQ(cache.wheel_work_j(), ecosim::wheel_work_j(p, v, v1, 1.0)) << k;
    v = v1 > 30 ? 20 : v1;
  }
  EXPECT_EQ(d_cached.items(), d_plain.items());
  EXPECT_GT(cache.hits(), 2000);  // most steps repeat the one before
}

TEST(MotorStepCache, ABrakingStepIsNeverReused) {
  const BevParams p = test::simple_vehicle();
  MotorStepCache cache;
  BevState s;
  s.soc_pct = 94;
  PowertrainDiagnostics d;
  cache.step(p, s, 20, 15, 1.0, d);
  cache.step(p, s, 20, 15, 1.0, d);  // the regeneration depends on the SOC, which moved
  EXPECT_EQ(cache.hits(), 0);
  cache.step(p, s, 20, 20, 1.0, d);
  cache.step(p, s, 20, 20, 1.0, d);
  EXPECT_EQ(cache.hits(), 1);
}

}  // namespace
}  // namespace ecosim
