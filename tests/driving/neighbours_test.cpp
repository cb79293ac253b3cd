#include "driving/neighbours.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "support/ring_states.hpp"
#include "util/rng.hpp"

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

// scan_all_neighbours against the reference, bit for bit.
std::string bits(double x) { return std::to_string(std::bit_cast<std::uint64_t>(x)); }

void expect_same_scan(const NeighbourScan& want, const NeighbourScan& got,
                      const std::string& where) {
  for (std::size_t k = 0; k < want.n.size(); ++k) {
    EXPECT_EQ(want.n[k].present, got.n[k].present) << where << " slot " << k;
    EXPECT_EQ(bits(want.n[k].gap_m), bits(got.n[k].gap_m)) << where << " slot " << k;
    EXPECT_EQ(bits(want.n[k].rate_mps), bits(got.n[k].rate_mps)) << where << " slot " << k;
  }
  EXPECT_EQ(want.left_overlap, got.left_overlap) << where;
  EXPECT_EQ(want.right_overlap, got.right_overlap) << where;
  EXPECT_EQ(want.own_overlap, got.own_overlap) << where;
}

void expect_all_scans_match(const test::Snapshot& s, const RingRoad& road, double L, double horizon,
                            const std::string& where) {
  std::vector<NeighbourScan> all;
  scan_all_neighbours(s.states, s.active, road, L, horizon, all);
  ASSERT_EQ(all.size(), s.states.size()) << where;
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    const std::string at = where + ", vehicle " + std::to_string(i);
    if (!s.active[i]) {
      expect_same_scan(NeighbourScan{}, all[i], at + " (inactive)");
      continue;
    }
    expect_same_scan(scan_neighbours(s.states, s.active, static_cast<int>(i), road, L, horizon),
                     all[i], at);
  }
}

// A ring position drawn to make the hard cases common: exact ties on a coarse grid, cars one car
// length or one ulp apart, both ends of [0, C), and positions a rounding error from 0 (o.s - me.s
// + C rounds to C there, which wrap_ring maps to 0).
double tricky_position(Rng& rng, double C, const std::vector<VehicleState>& others) {
  switch (rng.below(8)) {
    case 0:
      return static_cast<double>(rng.below(8)) * C / 8;  // coarse grid: ties
    case 1:
      if (!others.empty()) return others[rng.below(others.size())].s;  // exactly level
      return 0.0;
    case 2: {
      if (others.empty()) return 0.0;
      const double s = others[rng.below(others.size())].s;
      const double t = rng.below(2) ? std::nextafter(s, C) : std::nextafter(s, 0.0);
      return t < C ? t : s;
    }
    case 3: {
      const double edge[] = {0.0,      std::numeric_limits<double>::denorm_min(),
                             1e-300,   1e-17,
                             1e-15,    std::nextafter(C, 0.0),
                             C - 1e-13};
      return edge[rng.below(std::size(edge))];
    }
    case 4:
      if (!others.empty()) {  // about one car length from another car, either side
        const double s = others[rng.below(others.size())].s + (rng.below(2) ? 6.0 : -6.0) +
                         (static_cast<double>(rng.below(3)) - 1) * 1e-9;
        return wrap_ring(s, C);
      }
      return 0.0;
    default:
      return rng.uniform() * C;
  }
}

TEST(AllNeighbours, MatchTheReferenceScanOnRandomTraffic) {
  Rng rng(20261219);
  const double rings[] = {500.0, 123.456, 1000.0 / 3.0, 7.0};
  for (int config = 0; config < 3000; ++config) {
    const double C = rings[rng.below(std::size(rings))];
    const int lanes = 1 + static_cast<int>(rng.below(4));
    const RingRoad road = make_test_ring(C, lanes);
    const double L = rng.below(4) == 0 ? 0.0 : 6.0;
    const double horizons[] = {100.0, 0.0, 30.0, std::numeric_limits<double>::infinity()};
    const double horizon = horizons[rng.below(std::size(horizons))];
    test::Snapshot s;
    const int n = 1 + static_cast<int>(rng.below(40));
    for (int k = 0; k < n; ++k) {
      // Now and then a lane off the road or two lanes away, which must be ignored alike.
      const int lane = static_cast<int>(rng.below(static_cast<std::uint64_t>(lanes + 2))) - 1;
      const double speed = static_cast<double>(rng.below(5)) * 2.5 + rng.uniform();
      // Now and then a car in the middle of a lane change: on a line, seen in two lanes.
      const double lateral = rng.below(5) == 0 ? (rng.below(2) ? 1.8 : -1.8) : 0.0;
      s.add(tricky_position(rng, C, s.states), lane, speed, lateral);
      if (rng.below(6) == 0) s.active.back() = 0;
    }
    expect_all_scans_match(s, road, L, horizon, "configuration " + std::to_string(config));
    if (HasFailure()) return;
  }
}

// Issue 18, part 2: a car in the middle of a lane change is in both lanes its footprint overlaps.
TEST(Neighbours, ACarMidChangeIsSeenInBothLanes) {
  test::Snapshot s;
  const int me = s.add(100, 1, 22);
  // Ahead, moving from lane 1 into lane 2: its index is already 2, its centre on the line 1|2.
  s.add(130, 2, 20, -test::kHalfLane);
  const auto n = scan(s, me);
  ASSERT_TRUE(n[Neighbour::Front].present);
  ASSERT_TRUE(n[Neighbour::FrontLeft].present);
  EXPECT_DOUBLE_EQ(n[Neighbour::Front].gap_m, 24.0);
  EXPECT_DOUBLE_EQ(n[Neighbour::FrontLeft].gap_m, 24.0);
  EXPECT_FALSE(n[Neighbour::FrontRight].present);
  // Alongside on the line 0|1 (coming from lane 0): it blocks a move right, and the own lane.
  s.add(102, 1, 22, -test::kHalfLane);
  const auto m = scan(s, me);
  EXPECT_TRUE(m.own_overlap);
  EXPECT_TRUE(m.right_overlap);
  EXPECT_FALSE(m.left_overlap);
  expect_all_scans_match(s, test::ring3(), kCar, 100, "mid-change");
  // The changer sees its target (lane 2) as its own lane and its origin (lane 1) on its right.
  const auto c = scan(s, 1);
  ASSERT_TRUE(c[Neighbour::RearRight].present);
  EXPECT_DOUBLE_EQ(c[Neighbour::RearRight].gap_m, 22.0);  // the car at 102, 28 m behind
  EXPECT_FALSE(c[Neighbour::Front].present);
}

TEST(AllNeighbours, MatchTheReferenceOnTiesAndOverlaps) {
  // Three cars level in one lane, two level beside them, one overlapping behind on the right.
  test::Snapshot s;
  for (int k = 0; k < 3; ++k) s.add(100, 1, 20 + k);
  s.add(100, 2, 22);
  s.add(100, 2, 23);
  s.add(96, 0, 21);
  s.add(498, 1, 22);  // behind across s = 0 from the car at 2
  s.add(2, 1, 22);
  expect_all_scans_match(s, test::ring3(), kCar, 100, "ties");
  const auto all = [&] {
    std::vector<NeighbourScan> out;
    scan_all_neighbours(s.states, s.active, test::ring3(), kCar, 100, out);
    return out;
  }();
  // Of the two level cars, the first (lowest index) is the front-left neighbour.
  EXPECT_DOUBLE_EQ(all[0][Neighbour::FrontLeft].rate_mps, 2.0);
  EXPECT_TRUE(all[0].left_overlap);
  EXPECT_TRUE(all[0].right_overlap);
}

TEST(AllNeighbours, PositionsOffTheRingFallBackToTheReference) {
  test::Snapshot s;
  s.add(500, 0, 22);  // s == C: not a wrapped ring coordinate
  s.add(-3, 0, 22);
  s.add(10, 1, 22);
  s.add(std::nan(""), 1, 22);
  expect_all_scans_match(s, test::ring3(), kCar, 100, "off the ring");
}

}  // namespace
}  // namespace ecosim
