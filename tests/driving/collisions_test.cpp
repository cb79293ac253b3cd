// Each collision kind of spec section 2 on hand-made before/after snapshots.
#include "driving/collisions.hpp"

#include <gtest/gtest.h>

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
