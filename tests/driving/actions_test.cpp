#include "driving/actions.hpp"

#include <gtest/gtest.h>

namespace ecosim {
namespace {

const Kinematics kK{};

TEST(Actions, CommandedSpeedIsClampedToTheBounds) {
  EXPECT_DOUBLE_EQ(commanded_speed(20, Action::Accelerate, kK), 22.5);
  EXPECT_DOUBLE_EQ(commanded_speed(20, Action::HardDecelerate, kK), 17.22);  // 15 clamped
  EXPECT_DOUBLE_EQ(commanded_speed(26, Action::HardAccelerate, kK), 27.22);  // 31 clamped
  EXPECT_DOUBLE_EQ(commanded_speed(20, Action::MoveLeft, kK), 20.0);
  EXPECT_DOUBLE_EQ(commanded_speed(20, Action::Decelerate, kK), 17.5);
}

TEST(Actions, LaneChangesMoveOneLane) {
  EXPECT_EQ(commanded_lane(1, Action::MoveLeft), 2);
  EXPECT_EQ(commanded_lane(1, Action::MoveRight), 0);
  EXPECT_EQ(commanded_lane(1, Action::Accelerate), 1);
}

TEST(Actions, EdgeLanesMaskTheLaneChangeOffTheRoad) {
  const auto right = action_mask(20, 0, 3, false, false, kK);
  EXPECT_FALSE(right.allowed(Action::MoveRight));
  EXPECT_TRUE(right.allowed(Action::MoveLeft));
  const auto left = action_mask(20, 2, 3, false, false, kK);
  EXPECT_FALSE(left.allowed(Action::MoveLeft));
  EXPECT_TRUE(left.allowed(Action::MoveRight));
  EXPECT_EQ(action_mask(20, 1, 3, false, false, kK).count(), 7);
}

TEST(Actions, ParallelCarMasksTheLaneChange) {
  const auto m = action_mask(20, 1, 3, true, false, kK);
  EXPECT_FALSE(m.allowed(Action::MoveLeft));
  EXPECT_TRUE(m.allowed(Action::MoveRight));
  EXPECT_FALSE(action_mask(20, 1, 3, false, true, kK).allowed(Action::MoveRight));
}

TEST(Actions, SpeedBoundsMaskActionsThatCannotChangeTheSpeed) {
  const auto top = action_mask(27.22, 1, 3, false, false, kK);
  EXPECT_FALSE(top.allowed(Action::Accelerate));
  EXPECT_FALSE(top.allowed(Action::HardAccelerate));
  EXPECT_TRUE(top.allowed(Action::Decelerate));
  const auto bottom = action_mask(17.22, 1, 3, false, false, kK);
  EXPECT_FALSE(bottom.allowed(Action::Decelerate));
  EXPECT_FALSE(bottom.allowed(Action::HardDecelerate));
  EXPECT_TRUE(bottom.allowed(Action::Accelerate));
  // Just below the top the speed can still change, so accelerating is allowed (and clamped).
  EXPECT_TRUE(action_mask(27.0, 1, 3, false, false, kK).allowed(Action::HardAccelerate));
  EXPECT_TRUE(bottom.allowed(Action::Maintain));
}

TEST(Actions, NamesAreStable) {
  EXPECT_EQ(action_name(Action::Maintain), "maintain");
  EXPECT_EQ(action_name(Action::MoveRight), "move_right");
}

}  // namespace
}  // namespace ecosim
