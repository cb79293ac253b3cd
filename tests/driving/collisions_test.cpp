// Each collision kind of spec section 2 on hand-made before/after snapshots.
#include "driving/collisions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "support/ring_states.hpp"

namespace ecosim {
namespace {
using test::kCar;

std::vector<Collision> detect(const test::Snapshot& before, const test::Snapshot& after) {
  return detect_collisions(before.states, after.states, after.active, test::ring3(), kCar,
                           test::kCarWidth);
}

TEST(Collisions, RearEnd) {
  test::Snapshot b, a;
  b.add(100, 1, 30);
  b.add(120, 1, 10);
  a.add(125, 1, 30);  // front bumper 1 m behind the leader's front: overlapping
  a.add(130, 1, 10);
  const auto c = detect(b, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::RearEnd);
  EXPECT_EQ(c[0].lane, 1);
}

TEST(Collisions, TouchingIsNotACollision) {
  test::Snapshot b, a;
  b.add(100, 1, 20);
  b.add(106, 1, 20);
  a.add(120, 1, 20);
  a.add(126, 1, 20);
  EXPECT_TRUE(detect(b, a).empty());
}

TEST(Collisions, TwoCarsMergingIntoTheMiddleLane) {
  test::Snapshot b, a;
  b.add(100, 0, 20);
  b.add(103, 2, 20);  // 3 m apart longitudinally, outer lanes
  a.add(120, 1, 20);
  a.add(123, 1, 20);
  const auto c = detect(b, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::Merge);
  EXPECT_EQ(c[0].lane, 1);
}

TEST(Collisions, LaneSwapThatSumoMisses) {
  test::Snapshot b, a;
  b.add(100, 0, 20);
  b.add(100, 1, 20);
  a.add(120, 1, 20);
  a.add(120, 0, 20);
  const auto c = detect(b, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::LaneSwap);
}

TEST(Collisions, PassThroughWithoutOverlapAtTheEnd) {
  test::Snapshot b, a;
  b.add(100, 2, 30);
  b.add(110, 2, 10);
  a.add(130, 2, 30);  // jumped from 10 m behind to 10 m ahead of the other
  a.add(120, 2, 10);
  const auto c = detect(b, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::PassThrough);
}

TEST(Collisions, CarsHalfARingApartAreNotAPassThrough) {
  // Their shortest signed distance flips sign around C/2 without any passing.
  test::Snapshot b, a;
  b.add(97.14, 1, 24.51);
  b.add(353.18, 1, 20.37);
  a.add(121.65, 1, 24.51);
  a.add(373.55, 1, 20.37);
  EXPECT_TRUE(detect(b, a).empty());
}

TEST(Collisions, CutInOntoAnOccupiedSpotIsAMerge) {
  test::Snapshot b, a;
  b.add(100, 0, 20);
  b.add(102, 1, 20);
  a.add(120, 1, 20);
  a.add(122, 1, 20);
  const auto c = detect(b, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::Merge);
}

TEST(Collisions, ALaneChangerStillOccupiesItsOldLane) {
  test::Snapshot b, a;
  b.add(100, 0, 20);  // leaves lane 0 ...
  b.add(96, 0, 24);   // ... while the car behind runs into it there
  a.add(120, 1, 20);
  a.add(118, 0, 24);
  const auto c = detect(b, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::Merge);
  EXPECT_EQ(c[0].lane, 0);
}

// Lane changes of 2 s (spec section 2): a car mid-change has its target's index and its centre on
// the lane line (offset -+1.8 m towards its origin).
TEST(Collisions, TwoCarsMovingIntoTheMiddleOverTwoSecondsCollideWhenBothAreCentred) {
  test::Snapshot s0, s1, s2;
  s0.add(100, 0, 20);
  s0.add(103, 2, 20);
  s1.add(120, 1, 20, -test::kHalfLane);  // on the line 0|1
  s1.add(123, 1, 20, +test::kHalfLane);  // on the line 1|2: 3.6 m apart, no overlap yet
  EXPECT_TRUE(detect(s0, s1).empty());
  s2.add(140, 1, 20);
  s2.add(143, 1, 20);
  const auto c = detect(s1, s2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::Merge);
  EXPECT_EQ(c[0].lane, 1);
}

TEST(Collisions, ACarOnTheLineOverlapsBothLanesButNotTheNextLine) {
  test::Snapshot b2, a2;
  b2.add(100, 0, 20);
  b2.add(120, 2, 20);
  a2.add(120, 1, 20, -test::kHalfLane);  // on the line 0|1
  a2.add(140, 2, 20, -test::kHalfLane);  // on the line 1|2, level with it: 3.6 m apart
  EXPECT_TRUE(detect(b2, a2).empty());
  test::Snapshot b3, a3;
  b3.add(100, 0, 20);
  b3.add(96, 1, 20);
  a3.add(120, 1, 20, -test::kHalfLane);  // moved onto the line 0|1
  a3.add(116, 1, 20);                    // centred in lane 1, 4 m behind: 1.8 m apart sideways
  const auto c = detect(b3, a3);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::Merge);
  EXPECT_EQ(c[0].lane, 1);
}

TEST(Collisions, SwappingOverTwoSecondsMeetsOnTheLine) {
  test::Snapshot b, a;
  b.add(100, 0, 20);
  b.add(100, 1, 20);
  a.add(120, 1, 20, -test::kHalfLane);
  a.add(120, 0, 20, +test::kHalfLane);  // both centred on the line 0|1
  const auto c = detect(b, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::Merge);  // met on the line, before their order reversed
}

TEST(Collisions, OverlapAcrossTheRingStart) {
  test::Snapshot b, a;
  b.add(480, 1, 25);
  b.add(495, 1, 10);
  a.add(505 - 500, 1, 25);
  a.add(3, 1, 10);  // 2 m apart across s = 0
  const auto c = detect(b, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionKind::RearEnd);
}

TEST(Collisions, InactiveVehiclesAreIgnored) {
  test::Snapshot b, a;
  b.add(100, 1, 20);
  b.add(102, 1, 20);
  a.add(120, 1, 20);
  a.add(122, 1, 20);
  a.active[1] = 0;
  EXPECT_TRUE(detect(b, a).empty());
}

}  // namespace
}  // namespace ecosim

namespace ecosim {
namespace {

// The check as it was before issue 31 made it cheaper (every active pair sharing a lane through
// the whole test, in index order): the reference the faster one must equal on any snapshots.
std::vector<Collision> reference_collisions(const std::vector<VehicleState>& before,
                                            const std::vector<VehicleState>& after,
                                            const std::vector<char>& active, const RingRoad& road,
                                            double L, double w) {
  const double C = road.circumference_m, W = road.lane_width_m;
  const auto lanes = [](const VehicleState& v) {
    std::uint64_t b = std::uint64_t{1} << v.lane;
    if (changing_lane(v)) b |= std::uint64_t{1} << other_lane(v);
    return b;
  };
  std::vector<Collision> out;
  const int n = static_cast<int>(after.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const auto I = static_cast<std::size_t>(i), J = static_cast<std::size_t>(j);
      if (!active[I] || !active[J]) continue;
      if (((lanes(before[I]) | lanes(after[I])) & (lanes(before[J]) | lanes(after[J]))) == 0) {
        continue;
      }
      const double dyb = lateral_position_m(before[J], W) - lateral_position_m(before[I], W);
      const double dya = lateral_position_m(after[J], W) - lateral_position_m(after[I], W);
      const double dsb = ring_delta(before[I].s, before[J].s, C);
      const double dsa = ring_delta(after[I].s, after[J].s, C);
      const bool near = std::abs(dsb) < 0.25 * C && std::abs(dsa) < 0.25 * C;
      const bool at_end = std::abs(dsa) < L && std::abs(dya) < w;
      if (!at_end && near && std::abs(dyb) < w && std::abs(dya) < w && (dsb > 0) != (dsa > 0)) {
        out.push_back({i, j, CollisionKind::PassThrough, 0});
        continue;
      }
      const bool mid = near && std::abs(0.5 * (dsb + dsa)) < L && std::abs(0.5 * (dyb + dya)) < w;
      if (at_end || mid) out.push_back({i, j, CollisionKind::RearEnd, 0});
    }
  }
  return out;
}

// Random dense snapshots (40 vehicles on a short ring, lane changes under way, some inactive, steps
// of up to 20 m, wrapping at the ring's start): the same pairs, in the same order, as the
// reference.
TEST(Collisions, TheFastCheckFindsThePairsOfTheReferenceOnRandomTraffic) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const RingRoad road = test::ring3();
  const double C = road.circumference_m;
  int found = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<VehicleState> before(40), after(40);
    std::vector<char> active(40, 1);
    for (std::size_t i = 0; i < before.size(); ++i) {
      VehicleState& b = before[i];
      b.s = C * u(rng);
      b.lane = static_cast<int>(u(rng) * 3) % 3;
      b.speed = 20;
      const double half = 0.5 * road.lane_width_m;
      if (u(rng) < 0.2) b.lateral_m = b.lane > 0 && u(rng) < 0.5 ? -half : (b.lane < 2 ? half : 0);
      VehicleState& a = after[i];
      a = b;
      a.s = wrap_ring(b.s + 20 * u(rng), C);
      if (u(rng) < 0.1) a.lateral_m = 0;
      if (u(rng) < 0.05) active[i] = 0;
    }
    const auto fast = detect_collisions(before, after, active, road, kCar, test::kCarWidth);
    const auto ref = reference_collisions(before, after, active, road, kCar, test::kCarWidth);
    ASSERT_EQ(fast.size(), ref.size()) << "trial " << trial;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      EXPECT_EQ(fast[k].a, ref[k].a) << trial;
      EXPECT_EQ(fast[k].b, ref[k].b) << trial;
      EXPECT_EQ(fast[k].kind == CollisionKind::PassThrough,
                ref[k].kind == CollisionKind::PassThrough)
          << trial;
    }
    found += static_cast<int>(ref.size());
  }
  EXPECT_GT(found, 400);  // the snapshots hold many collisions of every kind
}

}  // namespace
}  // namespace ecosim
