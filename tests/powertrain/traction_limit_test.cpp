// The traction limit (spec section 8) against values worked out by hand on the round-number vehicle
// of support/simple_vehicle.hpp: T_mgMax = 205 N m, g = 10, r = 0.5 m, eta_gear = 1, so the motor
// gives at most 205 * 10 / 0.5 = 4100 N at the wheels; the road load is 100 N; M = 1000 kg. Over
// 1 s the car gains at most (4100 - 100) / 1000 = 4 m/s, and the brakes (5000 N m, 10,000 N) with
// the road load take at most 10.1 m/s.
#include "powertrain/traction_limit.hpp"

#include <gtest/gtest.h>

#include "powertrain/bev_powertrain.hpp"
#include "support/simple_vehicle.hpp"

namespace ecosim {
namespace {

TEST(TractionLimit, AMotoringCommandBeyondTheMotorIsCutToWhatItGives) {
  const TractionLimit limit(test::simple_vehicle());
  LimitCounts n;
  EXPECT_NEAR(limit.limit(10, 20, 1.0, n), 14.0, 1e-9);
  EXPECT_EQ(n.steps, 1);
  EXPECT_NEAR(n.cut_mps, 6.0, 1e-9);
  // Over 2 s the same force gives twice the speed.
  EXPECT_NEAR(limit.limit(10, 20, 2.0, n), 18.0, 1e-9);
  EXPECT_EQ(n.steps, 2);
}

TEST(TractionLimit, ACommandTheMotorCanGiveIsUntouchedToTheBit) {
  const TractionLimit limit(test::simple_vehicle());
  LimitCounts n;
  for (double v1 : {10.0, 12.5, 13.999999, 9.0, 0.0}) EXPECT_EQ(limit.limit(10, v1, 1.0, n), v1);
  EXPECT_EQ(n.steps, 0);
  EXPECT_EQ(n.cut_mps, 0.0);
}

TEST(TractionLimit, BrakingBeyondTheBrakesIsCutToWhatTheyTake) {
  const TractionLimit limit(test::simple_vehicle());
  LimitCounts n;
  EXPECT_NEAR(limit.limit(20, 5, 1.0, n), 9.9, 1e-9);  // 20 - (10000 + 100) / 1000
  EXPECT_EQ(n.steps, 1);
  EXPECT_NEAR(limit.limit(20, 10, 1.0, n), 10.0, 1e-12);  // within the brakes: untouched
  EXPECT_EQ(n.steps, 1);
}

TEST(TractionLimit, TheLimitedSpeedNeverSaturatesTheBackwardModel) {
  const BevParams p = test::simple_vehicle();
  const TractionLimit limit(p);
  LimitCounts n;
  for (double v0 = 0.5; v0 < 40; v0 += 0.37) {
    for (double v1 : {v0 + 4.5, v0 + 20, v0 - 11, 0.0}) {
      const double v = limit.limit(v0, std::max(v1, 0.0), 1.0, n);
      BevState s;
      s.soc_pct = 50;
      PowertrainDiagnostics d;
      bev_step(p, s, v0, v, 1.0, d);
      EXPECT_EQ(d.motor_torque_saturated, 0) << v0 << " -> " << v;
      EXPECT_EQ(d.brake_torque_saturated, 0) << v0 << " -> " << v;
      EXPECT_TRUE(limit.motor_can(v0, v, 1.0));
      // And it is the boundary: a millimetre per second more is beyond the motor.
      if (v1 > v0 + 4.5 - 1e-9) {
        EXPECT_FALSE(limit.motor_can(v0, v + 1e-6, 1.0)) << v0;
        EXPECT_NEAR(v, v0 + 4.0, 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace ecosim
