// The paper's two problem scenarios end to end: an episode on the fake traffic in which the ego
// and a car act out each scenario (and its near misses) through their policies, and the class the
// episode loop stores with the ego's collision.
#include <gtest/gtest.h>

#include "support/two_car_episode.hpp"

namespace ecosim {
namespace {

using Case = test::TwoCars;

// `lane_change_s`: 2 (the default world) or 1.
EpisodeResult run_case(const Case& c, int lane_change_s = 2) {
  return test::run_two_cars(c, lane_change_s);
}

// The class stored with the ego's collision in `step`; fails if there is none.
std::optional<ProblemScenario> ego_collision_class(const EpisodeResult& r, int step) {
  for (const CollisionRow& c : r.collision_rows) {
    if (c.a == 0 && c.step == step) return c.scenario;
  }
  ADD_FAILURE() << "no ego collision in step " << step;
  return std::nullopt;
}

bool ego_collided(const EpisodeResult& r) { return r.ego_collision_step.has_value(); }

TEST(ProblemScenarioEpisodes, BothOuterLanesIntoTheMiddleIsClassedAndStored) {
  // Ego right-most, the car left-most 3 m ahead; both move into the middle lane. Over 2 s they
  // pass the two lane lines, 3.6 m apart, and collide when both are centred in the middle.
  const Case c{"constant:move_left", "constant:move_right", 0, 100, 20, 2, 103, 20};
  EXPECT_EQ(ego_collision_class(run_case(c), 2), ProblemScenario::OuterLanesIntoMiddle);
  EXPECT_EQ(ego_collision_class(run_case(c, 1), 1), ProblemScenario::OuterLanesIntoMiddle);
}

TEST(ProblemScenarioEpisodes, OuterLanesNearMisses) {
  // The ego moves into the middle lane and a faster car there, 2 m behind its rear bumper at the
  // start, runs into it: an ego collision, but the car did not start in an outer lane.
  auto r = run_case({"constant:move_left", "constant:maintain", 0, 100, 20, 1, 92, 25});
  EXPECT_EQ(ego_collision_class(r, 1), ProblemScenario::None);
  // Both into the middle, but 7 m apart: no collision at all (the cars are 6 m long).
  r = run_case({"constant:move_left", "constant:move_right", 0, 100, 20, 2, 107, 20});
  EXPECT_FALSE(ego_collided(r));
}

TEST(ProblemScenarioEpisodes, OvertakeWhileTheCarInFrontMovesTheSameWayIsClassedAndStored) {
  // The ego (25 m/s) 3 m behind the car in front (20 m/s); both move left in the same step and
  // meet on the lane line.
  const Case c{"constant:move_left", "constant:move_left", 1, 100, 25, 1, 109, 20};
  EXPECT_EQ(ego_collision_class(run_case(c), 1), ProblemScenario::OvertakeCut);
  EXPECT_EQ(ego_collision_class(run_case(c, 1), 1), ProblemScenario::OvertakeCut);
}

TEST(ProblemScenarioEpisodes, OvertakeNearMisses) {
  // The car in front moves the other way in the same step: half-way through the step both still
  // overlap the lane they leave, where the ego runs into it, but it is not the overtaking scenario.
  auto r = run_case({"constant:move_left", "constant:move_right", 1, 100, 30, 1, 106, 20});
  EXPECT_EQ(ego_collision_class(r, 1), ProblemScenario::None);
  // The ego keeps its lane and runs into the car ahead: a rear-end, not the scenario.
  r = run_case({"constant:maintain", "constant:maintain", 1, 100, 25, 1, 109, 20});
  EXPECT_EQ(ego_collision_class(r, 1), ProblemScenario::None);
}

}  // namespace
}  // namespace ecosim
