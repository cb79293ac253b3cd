#include "driving/reward.hpp"

#include <gtest/gtest.h>

namespace ecosim {
namespace {

const RewardParams kP{};
constexpr double kGamma = 33.705 * 3.6e6 / 1609.344;

TEST(Reward, ComponentsAndWeightsByHand) {
  // 24.72 m/s: v = (24.72 - 22.22) / 2.5 = 1; headway far: h = 1; accelerate: u = -1; no energy
  // yet (below the floor): e = 0. R1 = 5 * 1 + 1 * 1 + 1 * (-1) = 5.
  const auto r = compute_reward(false, 24.72, RangeCat::Far, Action::Accelerate, {}, kP);
  EXPECT_DOUBLE_EQ(r.c, 0);
  EXPECT_NEAR(r.v, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.h, 1);
  EXPECT_DOUBLE_EQ(r.u, -1);
  EXPECT_DOUBLE_EQ(r.e, 0);
  EXPECT_NEAR(r.r1, 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.r2, 0);
  EXPECT_NEAR(r.total, 5.0, 1e-12);
}

TEST(Reward, CollisionDominates) {
  const auto r = compute_reward(true, 22.22, RangeCat::Close, Action::HardDecelerate, {}, kP);
  EXPECT_DOUBLE_EQ(r.c, -1);
  EXPECT_DOUBLE_EQ(r.h, -1);
  EXPECT_DOUBLE_EQ(r.u, -5);
  EXPECT_NEAR(r.r1, -10000 - 1 - 5, 1e-9);
}

TEST(Reward, EffortOfEachAction) {
  auto u = [](Action a) { return compute_reward(false, 22.22, RangeCat::Nominal, a, {}, kP).u; };
  EXPECT_EQ(u(Action::Maintain), 0);
  EXPECT_EQ(u(Action::Decelerate), -1);
  EXPECT_EQ(u(Action::MoveLeft), -3);
  EXPECT_EQ(u(Action::MoveRight), -3);
  EXPECT_EQ(u(Action::HardAccelerate), -5);
}

TEST(Reward, EnergyRateIsDMpgeDt) {
  // x = 2000 m, E = 1e6 J, V = 20 m/s, P = 1e4 W: e = (20e6 - 2e7) / 1e12 * gamma = 0 ...
  EXPECT_NEAR(energy_rate_feature({2000, 1e6, 20, 1e4}, kP), 0.0, 1e-12);
  // ... and at P = 5e3 W: e = (2e7 - 1e7) / 1e12 * gamma = 0.75396 MPGe/s.
  EXPECT_NEAR(energy_rate_feature({2000, 1e6, 20, 5e3}, kP), 1e-5 * kGamma, 1e-9);
  const auto r =
      compute_reward(false, 22.22, RangeCat::Nominal, Action::Maintain, {2000, 1e6, 20, 5e3}, kP);
  EXPECT_NEAR(r.r2, 5 * 1e-5 * kGamma, 1e-9);
}

TEST(Reward, EnergyRateIsZeroBelowTheFloorAndClipped) {
  EXPECT_EQ(energy_rate_feature({100, 5e4, 20, 1e5}, kP), 0.0);     // |E| < 1e5 J
  EXPECT_EQ(energy_rate_feature({100, -5e4, 20, 1e5}, kP), 0.0);    // net regeneration, small
  EXPECT_EQ(energy_rate_feature({1000, 1e5, 20, 1e6}, kP), -50.0);  // clipped
  EXPECT_EQ(energy_rate_feature({1000, 1e5, 20, -1e6}, kP), 50.0);
}

}  // namespace
}  // namespace ecosim
