// The safety add-on (issue 20) end to end on the fake traffic: each of the paper's two problem
// scenarios, staged so that the collision would come in the second step of the ego's 2-s lane
// change, makes the add-on give the change up and no collision happens; near misses that are not
// one of the scenarios trigger nothing; a change whose scenario is already under way does not
// start. Without the add-on the same episodes collide as the classifier says.
#include <gtest/gtest.h>

#include "policy/return_to_lane_driver.hpp"
#include "support/two_car_episode.hpp"

namespace ecosim {
namespace {

using Case = test::TwoCars;

EpisodeResult run_case(const Case& c, bool addon) {
  return test::run_two_cars(c, 2, addon ? EgoAddon::ReturnToLane : EgoAddon::None);
}

std::optional<ProblemScenario> ego_collision_class(const EpisodeResult& r) {
  for (const CollisionRow& row : r.collision_rows) {
    if (row.a == 0) return row.scenario;
  }
  return std::nullopt;
}

TEST(ReturnToLane, BothOuterLanesIntoTheMiddleIsAbortedAndAvoided) {
  // Ego right-most, the car left-most 3 m ahead; both start into the middle lane. Plain, they
  // collide when both are centred there (step 2). With the add-on the ego, on the lane line,
  // sees the car on the other line heading for the middle, and goes back.
  const Case c{"constant:move_left", "constant:move_right", 0, 100, 20, 2, 103, 20};
  const EpisodeResult plain = run_case(c, false);
  EXPECT_EQ(ego_collision_class(plain), ProblemScenario::OuterLanesIntoMiddle);
  EXPECT_EQ(plain.ego_addon_aborts, 0);
  const EpisodeResult with = run_case(c, true);
  EXPECT_FALSE(with.ego_collision_step.has_value());
  EXPECT_EQ(with.ego_addon_aborts, 1);
  EXPECT_EQ(with.ego_lane_changes, 1);  // the change started; taking it back is not another
}

TEST(ReturnToLane, OvertakeWhileTheCarInFrontMovesTheSameWayIsAbortedAndAvoided) {
  // The ego (25 m/s) 9 m behind the car in front (20 m/s), both moving left: after one step both
  // are on the line 4 m apart; plain, the ego runs into it once both are centred in the left lane.
  // With the add-on the ego goes back to the middle lane at the mid-change decision.
  const Case c{"constant:move_left", "constant:move_left", 1, 100, 25, 1, 115, 20};
  const EpisodeResult plain = run_case(c, false);
  EXPECT_EQ(plain.ego_collision_step, 2);
  EXPECT_EQ(ego_collision_class(plain), ProblemScenario::OvertakeCut);
  const EpisodeResult with = run_case(c, true);
  EXPECT_FALSE(with.ego_collision_step.has_value());
  EXPECT_EQ(with.ego_addon_aborts, 1);
}

TEST(ReturnToLane, NearMissesThatAreNotTheScenariosTriggerNothing) {
  // Both outer lanes into the middle, 7 m apart: beyond same_position_m (6 m).
  EXPECT_EQ(run_case({"constant:move_left", "constant:move_right", 0, 100, 20, 2, 107, 20}, true)
                .ego_addon_aborts,
            0);
  // The car in front moves the other way (right) while the ego moves left.
  EXPECT_EQ(run_case({"constant:move_left", "constant:move_right", 1, 100, 20, 1, 130, 20}, true)
                .ego_addon_aborts,
            0);
  // The car in front moves left but is beyond the front range (observation horizon, 100 m).
  EXPECT_EQ(run_case({"constant:move_left", "constant:move_left", 1, 100, 20, 1, 220, 20}, true)
                .ego_addon_aborts,
            0);
  // A car in the middle lane, alongside, not changing: the ego's move from the right is masked,
  // not aborted.
  EXPECT_EQ(run_case({"constant:move_left", "constant:maintain", 0, 100, 20, 1, 102, 20}, true)
                .ego_addon_aborts,
            0);
}

// Keeps its lane in the first step, then asks for a move left.
class LateMoveLeft final : public Driver {
 public:
  void begin_episode() override { step_ = 0; }
  DriverCommand decide(const DriverView& v, Rng&) override {
    const bool move = ++step_ == 2 && !changing_lane(v.self);
    return {v.self.speed, move ? v.self.lane + 1 : v.self.lane,
            move ? Action::MoveLeft : Action::Maintain};
  }

 private:
  int step_ = 0;
};

TEST(ReturnToLane, AChangeIntoAScenarioAlreadyUnderWayDoesNotStart) {
  // The car in front (25 m ahead) starts left in step 1; at step 2 the ego would start left
  // behind it while it is on the line: the add-on keeps the ego in its lane, as maintain.
  const Case c{"level0", "constant:move_left", 1, 100, 25, 1, 131, 20};
  const Plan plan = test::two_car_plan(c);
  ReturnToLaneDriver ego(std::make_unique<LateMoveLeft>(), {6.0, 100.0});
  const EpisodeResult r = test::run_two_cars(c, plan, ego);
  EXPECT_EQ(r.ego_addon_aborts, 1);
  EXPECT_EQ(r.ego_lane_changes, 0);
  LateMoveLeft plain;
  EXPECT_EQ(test::run_two_cars(c, plan, plain).ego_lane_changes, 1);
}

// Moves left in the first step, then, mid-change, takes the change back itself, as the FSM does in
// its mode P when the target's room vanishes.
class MoveLeftThenBack final : public Driver {
 public:
  DriverCommand decide(const DriverView& v, Rng&) override {
    if (changing_lane(v.self)) return {v.self.speed, other_lane(v.self), Action::MoveRight};
    return {v.self.speed, v.self.lane + 1, Action::MoveLeft};
  }
};

TEST(ReturnToLane, ADriverThatTakesItsChangeBackItselfIsNotAborted) {
  // The first scenario, staged as above: at the mid-change decision it is starting, but the
  // driver already goes back to its origin (the FSM's P): that is its own choice, not an abort,
  // and the episode is the driver's own.
  const Case c{"constant:move_left", "constant:move_right", 0, 100, 20, 2, 103, 20};
  const Plan plan = test::two_car_plan(c);
  ReturnToLaneDriver with(std::make_unique<MoveLeftThenBack>(), {6.0, 100.0});
  MoveLeftThenBack plain;
  const EpisodeResult a = test::run_two_cars(c, plan, plain);
  const EpisodeResult b = test::run_two_cars(c, plan, with);
  EXPECT_EQ(b.ego_addon_aborts, 0);
  EXPECT_EQ(b.ego_collision_step, a.ego_collision_step);
  EXPECT_EQ(b.ego_lane_changes, a.ego_lane_changes);
  EXPECT_EQ(b.distance_m, a.distance_m);
}

// The add-on wraps the FSM as it wraps a policy: its modes are still counted, and where no scenario
// starts the episode is the FSM's own.
TEST(ReturnToLane, AroundTheFsmWithoutAScenarioTheEpisodeIsTheFsms) {
  const Case c{"level0", "constant:maintain", 1, 100, 25, 1, 130, 20};
  Plan plan = test::two_car_plan(c);
  plan.ego = EgoKind::Fsm;
  const auto plain = make_ego_driver(plan);
  plan.config.ego_addon = EgoAddon::ReturnToLane;
  const auto with = make_ego_driver(plan);
  EXPECT_TRUE(with->reports_modes());
  const EpisodeResult a = test::run_two_cars(c, plan, *plain);
  const EpisodeResult b = test::run_two_cars(c, plan, *with);
  EXPECT_EQ(b.ego_addon_aborts, 0);
  EXPECT_EQ(b.fsm_mode_steps, a.fsm_mode_steps);
  EXPECT_EQ(b.distance_m, a.distance_m);
  EXPECT_EQ(b.ego_lane_changes, a.ego_lane_changes);
}

}  // namespace
}  // namespace ecosim
