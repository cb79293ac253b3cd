// The energy balance (spec section 8): over every step, the battery's energy is at least the
// wheels' work, 1/2 M (v1^2 - v0^2) + F(V) V dt, because every efficiency on the way is at most 1.
// A property test over random sequences of the seven actions' accelerations and of the FSM's
// continuous ones, speeds and SOCs (the regeneration derating at high SOC included), on the
// shipped Leaf-40-like vehicle and on a heavier test vehicle with a weaker motor
// (tests/data/vehicles/heavy-weak). With the traction limit no step breaks it; without it (the
// paper's backward model, kinematics.powertrain_limit none) the same sequences make energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "config/vehicle_file.hpp"
#include "powertrain/bev_powertrain.hpp"
#include "powertrain/step_motion.hpp"
#include "powertrain/traction_limit.hpp"
#include "util/data_dir.hpp"

namespace ecosim {
namespace {

const BevParams& leaf() {
  static const VehicleFile v = load_vehicle_file(default_vehicle_path());
  return v.params;
}

const BevParams& heavy_weak() {
  static const VehicleFile v =
      load_vehicle_file(data_dir().parent_path() / "tests/data/vehicles/heavy-weak/vehicle.yaml");
  return v.params;
}

struct Outcome {
  int steps = 0, violations = 0;
  PowertrainDiagnostics diag;
  LimitCounts cut;
};

// `sequences` random episodes of 200 1-s steps: each step one of the seven actions' accelerations
// (0, +-2.5, +-5 m/s^2) or, one step in four, a continuous one in [-6, 6] as the FSM commands; the
// speed bounds of the highway (17.22 to 27.22 m/s) or, one sequence in four, 0 to 35 m/s; the SOC
// at the start anywhere in [15, 99.5] %, one sequence in three above 88 % (the regeneration
// derating). With `limited`, each command goes through the traction limit first.
Outcome random_sequences(const BevParams& p, bool limited, int sequences, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double actions[] = {0.0, 2.5, -2.5, 5.0, -5.0, 0.0, 0.0};
  const TractionLimit limit(p);
  Outcome out;
  for (int k = 0; k < sequences; ++k) {
    const bool highway = k % 4 != 0;
    const double lo = highway ? 17.22 : 0.0, hi = highway ? 27.22 : 35.0;
    BevState s;
    s.soc_pct = k % 3 == 0 ? 88 + 11.5 * unit(rng) : 15 + 84.5 * unit(rng);
    double v = lo + (hi - lo) * unit(rng);
    for (int t = 0; t < 200; ++t) {
      const double a =
          unit(rng) < 0.25 ? -6 + 12 * unit(rng) : actions[static_cast<int>(unit(rng) * 7) % 7];
      double v1 = std::clamp(v + a, lo, hi);
      if (limited) v1 = limit.limit(v, v1, 1.0, out.cut);
      const double before = s.energy_j;
      bev_step(p, s, v, v1, 1.0, out.diag);
      ++out.steps;
      if (!energy_balance_holds(s.energy_j - before, wheel_work_j(p, v, v1, 1.0))) {
        ++out.violations;
      }
      v = v1;
    }
  }
  return out;
}

class EnergyBalance : public ::testing::TestWithParam<const char*> {
 protected:
  const BevParams& vehicle() const {
    return std::string(GetParam()) == "leaf" ? leaf() : heavy_weak();
  }
};

TEST_P(EnergyBalance, HoldsAtEveryStepWithTheTractionLimit) {
  const Outcome o = random_sequences(vehicle(), /*limited=*/true, 400, 2026);
  std::printf("%s with the limit: %d of %d steps break the balance, %lld commands cut\n",
              GetParam(), o.violations, o.steps, static_cast<long long>(o.cut.steps));
  EXPECT_EQ(o.steps, 80000);
  EXPECT_EQ(o.violations, 0);
  EXPECT_EQ(o.diag.motor_torque_saturated, 0);  // (1.5) never saturates
  EXPECT_EQ(o.diag.brake_torque_saturated, 0);
  EXPECT_GT(o.cut.steps, 1000);  // the limit had work to do
  EXPECT_GT(o.diag.regen_torque_limited + o.diag.steps, 0);
}

// The same sequences without the limit: the property test finds the backward model's flaw (the
// battery pays for the saturated torque, the car gains the full speed).
TEST_P(EnergyBalance, FailsWithoutTheLimitAsThePapersBackwardModelDoes) {
  const Outcome o = random_sequences(vehicle(), /*limited=*/false, 400, 2026);
  std::printf("%s without the limit: %d of %d steps break the balance, %lld saturate the motor\n",
              GetParam(), o.violations, o.steps,
              static_cast<long long>(o.diag.motor_torque_saturated));
  EXPECT_GT(o.violations, 1000);
  EXPECT_GT(o.diag.motor_torque_saturated, 1000);
}

INSTANTIATE_TEST_SUITE_P(Vehicles, EnergyBalance, ::testing::Values("leaf", "heavy_weak"));

// Spec section 8's figures for the Leaf-40-like vehicle: over one 1-s step at most +3.05 m/s from
// 17.22 m/s, +2.35 from 22.22 and +2.05 from 25.
TEST(TractionLimitOnTheLeaf, GivesTheSpecsFigures) {
  const TractionLimit limit(leaf());
  LimitCounts n;
  EXPECT_NEAR(limit.limit(17.22, 22.22, 1.0, n) - 17.22, 3.05, 0.005);
  EXPECT_NEAR(limit.limit(22.22, 27.22, 1.0, n) - 22.22, 2.35, 0.005);
  EXPECT_NEAR(limit.limit(25.0, 27.22, 1.0, n) - 25.0, 2.05, 0.005);
  // Accelerate (+2.5 m/s^2) is within the motor below about 21 m/s and beyond it above.
  EXPECT_EQ(limit.limit(19.0, 21.5, 1.0, n), 21.5);
  EXPECT_LT(limit.limit(23.0, 25.5, 1.0, n), 25.5);
  // Hard decelerate is always within the brakes.
  EXPECT_EQ(limit.limit(27.22, 22.22, 1.0, n), 22.22);
}

}  // namespace
}  // namespace ecosim
