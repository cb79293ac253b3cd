#include "driving/neighbours.hpp"

#include <gtest/gtest.h>

#include "support/ring_states.hpp"

namespace ecosim {
namespace {
using test::kCar;

NeighbourScan scan(const test::Snapshot& s, int self, double horizon = 100) {
  return scan_neighbours(s.states, s.active, self, test::ring3(), kCar, horizon);
}

TEST(Neighbours, FrontInOwnLaneWithBumperGapAndRate) {
  test::Snapshot s;
  const int me = s.add(100, 1, 25);
  s.add(130, 1, 20);  // front bumper 30 m ahead: bumper gap 24 m, closing at 5 m/s
  s.add(160, 1, 20);  // farther in the same lane: not the nearest
  const auto n = scan(s, me);
  ASSERT_TRUE(n[Neighbour::Front].present);
  EXPECT_DOUBLE_EQ(n[Neighbour::Front].gap_m, 24.0);
  EXPECT_DOUBLE_EQ(n[Neighbour::Front].rate_mps, -5.0);
  EXPECT_FALSE(n[Neighbour::FrontLeft].present);
  EXPECT_FALSE(n[Neighbour::RearRight].present);
}

TEST(Neighbours, SideLanesFrontAndRear) {
  test::Snapshot s;
  const int me = s.add(100, 1, 22);
  s.add(120, 2, 25);  // front-left, moving away at 3 m/s
  s.add(80, 2, 24);   // rear-left: gap 100 - 6 - 80 = 14, approaching at 2 m/s (d gap/dt = 22 - 24)
  s.add(150, 0, 22);  // front-right
  s.add(40, 0, 22);   // rear-right: gap 54
  const auto n = scan(s, me);
  EXPECT_DOUBLE_EQ(n[Neighbour::FrontLeft].gap_m, 14.0);
  EXPECT_DOUBLE_EQ(n[Neighbour::FrontLeft].rate_mps, 3.0);
  EXPECT_DOUBLE_EQ(n[Neighbour::RearLeft].gap_m, 14.0);
  EXPECT_DOUBLE_EQ(n[Neighbour::RearLeft].rate_mps, -2.0);
  EXPECT_DOUBLE_EQ(n[Neighbour::FrontRight].gap_m, 44.0);
  EXPECT_DOUBLE_EQ(n[Neighbour::RearRight].gap_m, 54.0);
  EXPECT_FALSE(n[Neighbour::Front].present);
  EXPECT_FALSE(n.left_overlap);
  EXPECT_FALSE(n.right_overlap);
}

TEST(Neighbours, WrapAroundTheRing) {
  test::Snapshot s;
  const int me = s.add(490, 0, 22);
  s.add(15, 0, 22);                   // 25 m ahead across s = 0: gap 19
  s.add(470, 1, 22);                  // 20 m behind on the left: gap 14
  const int other = s.add(5, 1, 22);  // 15 m ahead on the left, across s = 0
  const auto n = scan(s, me);
  EXPECT_NEAR(n[Neighbour::Front].gap_m, 19.0, 1e-9);
  EXPECT_NEAR(n[Neighbour::RearLeft].gap_m, 14.0, 1e-9);
  EXPECT_NEAR(n[Neighbour::FrontLeft].gap_m, 9.0, 1e-9);
  // Seen from the car at s = 5 in lane 1: the ego is 15 m behind on the right.
  EXPECT_NEAR(scan(s, other)[Neighbour::RearRight].gap_m, 9.0, 1e-9);
}

TEST(Neighbours, CarAlongsideIsFrontSideWithNegativeGapAndMarksOverlap) {
  test::Snapshot s;
  const int me = s.add(100, 1, 22);
  s.add(100, 2, 22);  // exactly level on the left: counts as front-left
  s.add(97, 0, 22);   // 3 m behind on the right, overlapping: rear-right with gap -3
  const auto n = scan(s, me);
  EXPECT_DOUBLE_EQ(n[Neighbour::FrontLeft].gap_m, -6.0);
  EXPECT_FALSE(n[Neighbour::RearLeft].present);
  EXPECT_DOUBLE_EQ(n[Neighbour::RearRight].gap_m, -3.0);
  EXPECT_TRUE(n.left_overlap);
  EXPECT_TRUE(n.right_overlap);
}

TEST(Neighbours, OverlapIsStrictlyLessThanOneCarLength) {
  test::Snapshot s;
  const int me = s.add(100, 1, 22);
  s.add(106, 2, 22);  // bumpers touch: gap 0, no overlap
  s.add(94.001, 0, 22);
  auto n = scan(s, me);
  EXPECT_FALSE(n.left_overlap);
  EXPECT_TRUE(n.right_overlap);  // 5.999 m behind: overlapping by 1 mm
}

TEST(Neighbours, BeyondTheHorizonIsAbsent) {
  test::Snapshot s;
  const int me = s.add(100, 1, 22);
  s.add(206, 1, 22);  // gap exactly 100: present
  s.add(300, 2, 22);  // gap 194: absent
  const auto n = scan(s, me);
  EXPECT_TRUE(n[Neighbour::Front].present);
  EXPECT_DOUBLE_EQ(n[Neighbour::Front].gap_m, 100.0);
  EXPECT_FALSE(n[Neighbour::FrontLeft].present);
  s.states[1].s = 206.5;
  EXPECT_FALSE(scan(s, me)[Neighbour::Front].present);
}

TEST(Neighbours, InactiveVehiclesAndLanesTwoAwayAreIgnored) {
  test::Snapshot s;
  const int me = s.add(100, 0, 22);
  s.add(120, 0, 22);
  s.active[1] = 0;
  s.add(110, 2, 22);  // two lanes away: not a neighbour
  const auto n = scan(s, me);
  for (const auto& k : n.n) EXPECT_FALSE(k.present);
}

}  // namespace
}  // namespace ecosim
