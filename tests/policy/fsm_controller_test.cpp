#include "policy/fsm_controller.hpp"

#include <gtest/gtest.h>

namespace ecosim {
namespace {

const Kinematics kK{};

NeighbourScan with(Neighbour n, double gap, double rate) {
  NeighbourScan s;
  s.n[static_cast<std::size_t>(n)] = {true, gap, rate};
  return s;
}

TEST(FsmController, EmptyRoadCruisesTowardsTheTopSpeed) {
  FsmController f;
  const auto d = f.decide(NeighbourScan{}, 20.0, 1, 3, kK);
  EXPECT_EQ(d.mode, FsmMode::C);  // p2: no car in front
  EXPECT_NEAR(d.accel_mps2, 0.3 * (27.22 - 20.0), 1e-12);
  EXPECT_EQ(d.lane_change, 0);
  EXPECT_EQ(d.nearest, Action::Accelerate);  // 2.17 m/s^2 is closest to 2.5
}

TEST(FsmController, AdaptiveCruiseBehindACloseCar) {
  FsmController f;
  // d_fc = 30 < t_cc v + d_over = 73: stays in A; a = 0.1 (30 - 2 * 20) + 0.1 * (-1) = -1.1.
  auto s = with(Neighbour::Front, 30.0, -1.0);
  s.left_overlap = s.right_overlap = true;  // no room to either side
  const auto d = f.decide(s, 20.0, 1, 3, kK);
  EXPECT_EQ(d.mode, FsmMode::A);
  EXPECT_NEAR(d.accel_mps2, -1.1, 1e-12);
  EXPECT_EQ(d.nearest, Action::Maintain);
}

TEST(FsmController, ChangesLaneWhenTheLeftLaneIsFreeAndFaster) {
  FsmController f;
  // A car 30 m ahead (a = -1.0); the left lane is empty (a_l = a_max = 4 > a + 2).
  const auto d = f.decide(with(Neighbour::Front, 30.0, 0.0), 20.0, 1, 3, kK);
  EXPECT_EQ(d.mode, FsmMode::L);
  EXPECT_EQ(d.lane_change, +1);
  EXPECT_EQ(d.nearest, Action::MoveLeft);
  // A change of 1 s completes within the step: back to A (then C on an empty road).
  EXPECT_NE(f.decide(NeighbourScan{}, 20.0, 2, 3, kK).mode, FsmMode::L);
}

// Changes of 2 s: after one step the car is on the line with its target's index (2) and its
// origin (1) on the right; p5 fails there.
TEST(FsmController, LStaysUntilTheLaneCentreAndKeepsTheAdaptiveCruise) {
  FsmController f;
  ASSERT_EQ(f.decide(with(Neighbour::Front, 30.0, 0.0), 20.0, 1, 3, kK).mode, FsmMode::L);
  // Mid-change: a car 25 m ahead in the target, room there: L goes on (0) with the ACC
  // acceleration a = 0.1 (25 - 40) = -1.5.
  const auto mid = f.decide(with(Neighbour::Front, 25.0, 0.0), 20.0, 2, 3, kK, /*origin=*/1);
  EXPECT_EQ(mid.mode, FsmMode::L);
  EXPECT_EQ(mid.lane_change, 0);
  EXPECT_NEAR(mid.accel_mps2, -1.5, 1e-12);
  // At the target's centre: L -> A.
  EXPECT_EQ(f.decide(with(Neighbour::Front, 25.0, 0.0), 20.0, 2, 3, kK).mode, FsmMode::A);
}

TEST(FsmController, PIsReachedWhenTheTargetsRoomVanishesMidChangeAndTheCarGoesBack) {
  FsmController f;
  ASSERT_EQ(f.decide(with(Neighbour::Front, 30.0, 0.0), 20.0, 1, 3, kK).mode, FsmMode::L);
  NeighbourScan s = with(Neighbour::Front, 30.0, 0.0);
  s.own_overlap = true;  // a car came alongside in the target lane
  const auto p = f.decide(s, 20.0, 2, 3, kK, /*origin=*/1);
  EXPECT_EQ(p.mode, FsmMode::P);
  EXPECT_EQ(p.lane_change, -1);  // back to lane 1, which has room
  EXPECT_EQ(p.nearest, Action::MoveRight);
  // Back at lane 1's centre: P -> A.
  EXPECT_EQ(f.decide(with(Neighbour::Front, 30.0, 0.0), 20.0, 1, 3, kK).mode, FsmMode::A);
  // No room at the origin either: P goes on, since SUMO cannot hold a car on the line.
  f.reset();
  ASSERT_EQ(f.decide(with(Neighbour::Front, 30.0, 0.0), 20.0, 1, 3, kK).mode, FsmMode::L);
  s.right_overlap = true;
  const auto stuck = f.decide(s, 20.0, 2, 3, kK, 1);
  EXPECT_EQ(stuck.mode, FsmMode::P);
  EXPECT_EQ(stuck.lane_change, 0);
}

TEST(FsmController, PrefersTheRightOnlyWhenItIsBetterThanTheLeft) {
  FsmController f;
  auto s = with(Neighbour::Front, 30.0, 0.0);
  s.n[static_cast<std::size_t>(Neighbour::FrontLeft)] = {true, 35.0, 0.0};  // a_l = -0.5
  const auto d = f.decide(s, 20.0, 1, 3, kK);
  EXPECT_EQ(d.mode, FsmMode::R);  // a_r = 4 > a + 2 and > a_l
  EXPECT_EQ(d.lane_change, -1);
}

TEST(FsmController, NoLaneChangeIntoAMissingLaneOrBesideACar) {
  FsmController f;
  auto s = with(Neighbour::Front, 30.0, 0.0);
  EXPECT_EQ(f.decide(s, 20.0, 2, 3, kK).lane_change, -1);  // left-most lane: goes right
  f.reset();
  s.right_overlap = true;
  EXPECT_EQ(f.decide(s, 20.0, 2, 3, kK).mode, FsmMode::A);
}

TEST(FsmController, TheTraceHoldsWhatTheDecisionEvaluated) {
  FsmController f;
  // v = 20: t_cc v = 70, so d_fc = 30 gives p1 (30 < 67) and not p2; a = 0.1 (30 - 40) - 0.1 =
  // -1.1; the left lane is empty (a_l = a_max = 4, p3l, p4l) and free (p6l); p4c: 30 > 20.
  const auto d = f.decide(with(Neighbour::Front, 30.0, -1.0), 20.0, 1, 3, kK);
  const FsmTrace& t = d.trace;
  EXPECT_EQ(t.mode_before, FsmMode::A);
  EXPECT_EQ(t.mode, FsmMode::L);
  EXPECT_TRUE(t.p1);
  EXPECT_FALSE(t.p2);
  EXPECT_TRUE(t.p3l && t.p4l && t.p4c && t.p5 && t.p6l && t.p6r);
  EXPECT_FALSE(t.p3r);  // a_r = a_l: the right is not better than the left
  EXPECT_DOUBLE_EQ(t.d_fc_m, 30.0);
  EXPECT_NEAR(t.a_acc_mps2, -1.1, 1e-12);
  EXPECT_DOUBLE_EQ(t.a_l_mps2, 4.0);
  EXPECT_DOUBLE_EQ(t.a_r_mps2, 4.0);
  EXPECT_NEAR(t.a_wanted_mps2, -1.1, 1e-12);
  // The next decision, mid-change, starts from L.
  EXPECT_EQ(f.decide(NeighbourScan{}, 20.0, 2, 3, kK, 1).trace.mode_before, FsmMode::L);
}

// FSM17's acceleration is applied directly: with the traction limit (the default) ecosim adds no
// bound of its own; without it (the world before issue 30) it is clamped to +-5 m/s^2 as it was.
TEST(FsmController, AccelerationIsUnboundedWithTheTractionLimitAndClampedWithout) {
  FsmController f;
  // a = 0.1 (2 - 2 * 25) + 0.1 * (-8) = -5.6.
  const auto d = f.decide(with(Neighbour::Front, 2.0, -8.0), 25.0, 0, 3, kK);
  EXPECT_NEAR(d.accel_mps2, -5.6, 1e-12);
  EXPECT_EQ(d.nearest, Action::HardDecelerate);
  Kinematics none = kK;
  none.powertrain_limit = PowertrainLimit::None;
  f.reset();
  const auto c = f.decide(with(Neighbour::Front, 2.0, -8.0), 25.0, 0, 3, none);
  EXPECT_DOUBLE_EQ(c.accel_mps2, -5.0);
  EXPECT_NEAR(c.trace.a_wanted_mps2, -5.6, 1e-12);
}

}  // namespace
}  // namespace ecosim
