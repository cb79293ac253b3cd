// The learner is told what was carried out (issue 18): with lane changes and deceleration masked,
// a uniform policy draws them often, yet they are carried out as maintain, recorded with the
// probability of maintain, and the learner never visits the masked pairs.
#include "training/learning_ego.hpp"

#include <gtest/gtest.h>

namespace ecosim {
namespace {

TEST(LearningEgo, LearnsFromTheActionCarriedOutNotTheOneDrawn) {
  LearningEgo ego(JaakkolaParams{}, kLevelKObservations);
  ego.begin_episode();
  const Kinematics kin;
  const ObservationParams op;
  const NeighbourScan scan;  // an empty road
  VehicleState self;
  self.lane = 0;
  self.speed = kin.speed_min_mps;  // decelerating cannot change the speed
  // One lane: no lane change is possible.
  const ActionMask mask = action_mask(self.speed, self.lane, 1, false, false, kin);
  ASSERT_FALSE(mask.allowed(Action::MoveLeft));
  ASSERT_FALSE(mask.allowed(Action::Decelerate));
  const DriverView view{scan, self, 1, 50.0, mask, kin, op};
  Rng rng(4);
  int maintain = 0;
  std::int64_t o = -1;
  for (int t = 0; t < 200; ++t) {
    const DriverCommand c = ego.decide(view, rng);
    ASSERT_TRUE(mask.allowed(c.action)) << action_name(c.action);
    if (c.action == Action::Maintain) ++maintain;
    o = c.observed;
    ego.on_ego_decision({c.observed, c.action, RewardComponents{}});
  }
  EXPECT_GT(maintain, 0);
  const auto& entry = ego.learner().table().at(static_cast<std::uint32_t>(o));
  for (Action a :
       {Action::Decelerate, Action::HardDecelerate, Action::MoveLeft, Action::MoveRight}) {
    EXPECT_EQ(entry.k_a[static_cast<std::size_t>(a)], 0u) << action_name(a);
  }
  EXPECT_EQ(entry.k_a[0] + entry.k_a[1] + entry.k_a[3], 200u);
}

}  // namespace
}  // namespace ecosim
