// The anatomy of an ego collision (issue 32), one staged scene of the fake traffic per class: the
// ego merging into a car, a car cutting in, both moving, a rear-end into the car ahead and one from
// behind. The ego and one level-1 car drive constant actions (support/two_car_episode.hpp).
#include "episode/collision_anatomy.hpp"

#include <gtest/gtest.h>

#include "support/two_car_episode.hpp"

namespace ecosim {
namespace {

// The anatomy of the ego's collision; fails if there is none.
CollisionAnatomy anatomy(const test::TwoCars& c) {
  const EpisodeResult r = test::run_two_cars(c);
  for (const CollisionRow& row : r.collision_rows) {
    if (row.a == 0) {
      EXPECT_TRUE(row.anatomy.has_value());
      return row.anatomy.value_or(CollisionAnatomy{});
    }
    EXPECT_FALSE(row.anatomy.has_value()) << "a collision of two other cars has no anatomy";
  }
  ADD_FAILURE() << "no ego collision";
  return {};
}

constexpr int kMoveLeft = static_cast<int>(Action::MoveLeft);
constexpr int kMaintain = static_cast<int>(Action::Maintain);

TEST(CollisionAnatomy, TheEgoMergingIntoACarBehindInTheTargetLane) {
  // The ego (20 m/s) moves left; a car in the target lane, 2 m behind its rear bumper at 25 m/s,
  // runs into it in the first step of the change.
  const CollisionAnatomy a =
      anatomy({"constant:move_left", "constant:maintain", 0, 100, 20, 1, 92, 25});
  EXPECT_EQ(a.mover, CollisionMover::Ego);
  EXPECT_FALSE(a.change_steps_apart);
  EXPECT_FALSE(a.struck_from_behind);  // a merge, not a rear-end
  EXPECT_EQ(a.other_level, 1);
  EXPECT_EQ(a.ego_action, kMoveLeft);
  EXPECT_EQ(a.ego_mode, -1);
  ASSERT_TRUE(a.ego_change);
  EXPECT_EQ(a.ego_change->step, 1);
  EXPECT_EQ(a.ego_change->action, kMoveLeft);
  ASSERT_TRUE(a.change_of && a.change);
  EXPECT_EQ(*a.change_of, CollisionMover::Ego);
  // The room in the target lane when the change started: nobody ahead, the car 2 m behind,
  // closing at 5 m/s.
  EXPECT_FALSE(a.change->target_front.present);
  ASSERT_TRUE(a.change->target_rear.present);
  EXPECT_NEAR(a.change->target_rear.gap_m, 2.0, 1e-9);
  EXPECT_NEAR(-a.change->target_rear.rate_mps, 5.0, 1e-9);
}

TEST(CollisionAnatomy, ACarCuttingInFrontOfTheEgo) {
  // A car 2 m ahead of the ego's front bumper in the next lane, at 20 m/s, moves into the ego's
  // lane; the ego keeps its lane at 25 m/s.
  const CollisionAnatomy a =
      anatomy({"constant:maintain", "constant:move_right", 0, 100, 25, 1, 108, 20});
  EXPECT_EQ(a.mover, CollisionMover::Other);
  EXPECT_EQ(a.ego_action, kMaintain);
  EXPECT_FALSE(a.ego_change);
  ASSERT_TRUE(a.change_of && a.change);
  EXPECT_EQ(*a.change_of, CollisionMover::Other);
  EXPECT_EQ(a.change->action, -1);  // a car's action is not kept
  // The ego was the car behind in the cutting car's target lane: 2 m, closing at 5 m/s.
  ASSERT_TRUE(a.change->target_rear.present);
  EXPECT_NEAR(a.change->target_rear.gap_m, 2.0, 1e-9);
  EXPECT_NEAR(-a.change->target_rear.rate_mps, 5.0, 1e-9);
}

TEST(CollisionAnatomy, BothFromTheOuterLanesIntoTheMiddle) {
  const CollisionAnatomy a =
      anatomy({"constant:move_left", "constant:move_right", 0, 100, 20, 2, 103, 20});
  EXPECT_EQ(a.mover, CollisionMover::Both);
  ASSERT_TRUE(a.change_steps_apart);
  EXPECT_EQ(*a.change_steps_apart, 0);  // both started at step 1
  ASSERT_TRUE(a.change_of);
  EXPECT_EQ(*a.change_of, CollisionMover::Ego);  // the ego's change is the one reported
}

TEST(CollisionAnatomy, RearEndsIntoTheCarAheadAndFromBehind) {
  // The ego at 25 m/s, 6 m behind a car at 17.22 m/s in its lane.
  CollisionAnatomy a =
      anatomy({"constant:maintain", "constant:maintain", 1, 100, 25, 1, 112, 17.22});
  EXPECT_EQ(a.mover, CollisionMover::Neither);
  ASSERT_TRUE(a.struck_from_behind);
  EXPECT_FALSE(*a.struck_from_behind);
  EXPECT_FALSE(a.change_of);
  // The same with the ego in front.
  a = anatomy({"constant:maintain", "constant:maintain", 1, 112, 17.22, 1, 100, 25});
  EXPECT_EQ(a.mover, CollisionMover::Neither);
  ASSERT_TRUE(a.struck_from_behind);
  EXPECT_TRUE(*a.struck_from_behind);
}

}  // namespace
}  // namespace ecosim
