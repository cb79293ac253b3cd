#include "driving/observation.hpp"

#include <gtest/gtest.h>

namespace ecosim {
namespace {

const ObservationParams kP{};

TEST(Observation, RangeCategoryBoundaries) {
  EXPECT_EQ(range_category(-6.0, kP), RangeCat::Close);
  EXPECT_EQ(range_category(19.999, kP), RangeCat::Close);
  EXPECT_EQ(range_category(20.0, kP), RangeCat::Nominal);
  EXPECT_EQ(range_category(39.999, kP), RangeCat::Nominal);
  EXPECT_EQ(range_category(40.0, kP), RangeCat::Far);
}

TEST(Observation, RateCategoryBoundaries) {
  EXPECT_EQ(rate_category(-0.5001, kP), RateCat::Approaching);
  EXPECT_EQ(rate_category(-0.5, kP), RateCat::Stable);
  EXPECT_EQ(rate_category(0.0, kP), RateCat::Stable);
  EXPECT_EQ(rate_category(0.5, kP), RateCat::Stable);
  EXPECT_EQ(rate_category(0.5001, kP), RateCat::MovingAway);
}

NeighbourScan empty_scan() { return {}; }

TEST(Observation, AbsentNeighboursAreFarAndStable) {
  const Observation o = observe_level_k(empty_scan(), 1, 3, kP);
  for (int k = 0; k < kNeighbourCount; ++k) {
    EXPECT_EQ(o.range(static_cast<Neighbour>(k)), RangeCat::Far);
    EXPECT_EQ(o.rate(static_cast<Neighbour>(k)), RateCat::Stable);
  }
  EXPECT_EQ(o.lane(), LaneCat::Middle);
  EXPECT_EQ(observe_level_k(empty_scan(), 0, 3, kP).lane(), LaneCat::Right);
  EXPECT_EQ(observe_level_k(empty_scan(), 2, 3, kP).lane(), LaneCat::Left);
}

TEST(Observation, PresentNeighboursAreCategorised) {
  NeighbourScan s;
  s.n[static_cast<int>(Neighbour::Front)] = {true, 10.0, -2.0};
  s.n[static_cast<int>(Neighbour::RearRight)] = {true, 25.0, 1.0};
  const Observation o = observe_level_k(s, 1, 3, kP);
  EXPECT_EQ(o.range(Neighbour::Front), RangeCat::Close);
  EXPECT_EQ(o.rate(Neighbour::Front), RateCat::Approaching);
  EXPECT_EQ(o.range(Neighbour::RearRight), RangeCat::Nominal);
  EXPECT_EQ(o.rate(Neighbour::RearRight), RateCat::MovingAway);
}

TEST(Observation, AvSpeedAndSocBoundaries) {
  auto speed_cat = [](double v) { return observe_av({}, 1, 3, v, 50, kP).values[11]; };
  auto soc_cat = [](double soc) { return observe_av({}, 1, 3, 20, soc, kP).values[12]; };
  EXPECT_EQ(speed_cat(17.22), 0);
  EXPECT_EQ(speed_cat(17.23), 1);
  EXPECT_EQ(speed_cat(22.22), 1);
  EXPECT_EQ(speed_cat(22.23), 2);
  EXPECT_EQ(soc_cat(69.99), 0);
  EXPECT_EQ(soc_cat(70.0), 1);
  EXPECT_EQ(soc_cat(79.99), 1);
  EXPECT_EQ(soc_cat(80.0), 2);
}

TEST(Observation, IndexIsBaseThreeAndCoversTheSpace) {
  Observation o;
  EXPECT_EQ(o.index(), 0u);
  o.values.fill(2);
  o.count = kLevelKObservations;
  EXPECT_EQ(o.index(), kLevelKStates - 1);
  o.count = kAvObservations;
  EXPECT_EQ(o.index(), kAvStates - 1);
  Observation p;
  p.values[0] = 1;   // front range nominal
  p.values[10] = 2;  // left lane
  EXPECT_EQ(p.index(), 1u + 2u * 59049u);
}

}  // namespace
}  // namespace ecosim
