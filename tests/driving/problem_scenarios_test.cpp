// The paper's two problem scenarios of an ego collision and their near misses, on hand-made
// before/after snapshots (vehicle 0 is the ego).
#include "driving/problem_scenarios.hpp"

#include <gtest/gtest.h>

#include "support/ring_states.hpp"

namespace ecosim {
namespace {
using test::kCar;

ProblemScenario classify(const test::Snapshot& before, const test::Snapshot& after, int other) {
  return classify_problem_scenario(before.states, after.states, before.active, 0, other,
                                   test::ring3(), kCar, {.front_range_m = 100});
}

// Ego in lane `ego_lane` at s = 100, the other car in `other_lane` at 100 + offset; both move to
// the lanes given.
ProblemScenario outer(int ego_lane, int ego_to, int other_lane, int other_to, double offset) {
  test::Snapshot b, a;
  b.add(100, ego_lane, 20);
  b.add(100 + offset, other_lane, 20);
  a.add(120, ego_to, 20);
  a.add(120 + offset, other_to, 20);
  return classify(b, a, 1);
}

TEST(ProblemScenarios, BothOuterLanesIntoTheMiddle) {
  EXPECT_EQ(outer(0, 1, 2, 1, 3.0), ProblemScenario::OuterLanesIntoMiddle);
  EXPECT_EQ(outer(2, 1, 0, 1, -5.9), ProblemScenario::OuterLanesIntoMiddle);
  EXPECT_EQ(outer(0, 1, 2, 1, 6.0), ProblemScenario::OuterLanesIntoMiddle);  // the threshold
}

// Lane changes of 2 s: manoeuvres that overlap in time. A car mid-change has its target's index
// and its centre on the lane line, -+1.8 m towards the lane it came from.
TEST(ProblemScenarios, OuterLanesIntoTheMiddleStartedOneStepApart) {
  test::Snapshot b, a;
  b.add(100, 1, 20, -test::kHalfLane);  // the ego, half-way from lane 0 into lane 1
  b.add(103, 2, 20);                    // the other starts its change from lane 2 now
  a.add(120, 1, 20);                    // the ego centred in the middle
  a.add(123, 1, 20, +test::kHalfLane);  // the other on the line 1|2: 1.8 m from the ego
  EXPECT_EQ(classify(b, a, 1), ProblemScenario::OuterLanesIntoMiddle);
  // Both in the second half of their changes.
  test::Snapshot b2, a2;
  b2.add(100, 1, 20, -test::kHalfLane);
  b2.add(103, 1, 20, +test::kHalfLane);
  a2.add(120, 1, 20);
  a2.add(123, 1, 20);
  EXPECT_EQ(classify(b2, a2, 1), ProblemScenario::OuterLanesIntoMiddle);
  // The ego's change ended a step before: a cut-in by the other, not the scenario.
  test::Snapshot b3, a3;
  b3.add(100, 1, 20);
  b3.add(103, 2, 20);
  a3.add(120, 1, 20);
  a3.add(123, 1, 20, +test::kHalfLane);
  EXPECT_EQ(classify(b3, a3, 1), ProblemScenario::None);
}

// "In an almost parallel longitudinal position ... simultaneously start": the distance is the one
// when the ego's change began. In the second step of a 2-s change the cars may be more than a car
// length apart at the step's start, or may have come level only then.
TEST(ProblemScenarios, OuterLanesIntoTheMiddleJudgedWhereTheChangesBegan) {
  test::Snapshot start, b, a;
  start.add(80, 0, 20);  // a step before: both centred in the outer lanes, 4 m apart
  start.add(84, 2, 24);
  b.add(100, 1, 20, -test::kHalfLane);  // both on their lines; the other has drawn 8 m ahead
  b.add(108, 1, 24, +test::kHalfLane);
  a.add(120, 1, 20);
  a.add(131, 1, 22);
  const auto classify_from = [&](const test::Snapshot& began) {
    return classify_problem_scenario(b.states, a.states, b.active, 0, 1, test::ring3(), kCar,
                                     {.front_range_m = 100}, began.states);
  };
  EXPECT_EQ(classify_from(start), ProblemScenario::OuterLanesIntoMiddle);
  EXPECT_EQ(classify_from(b), ProblemScenario::None);  // judged at the fatal step's start
  // Far apart when they began, level only at the fatal step's start: not the scenario.
  test::Snapshot far;
  far.add(80, 0, 20);
  far.add(95, 2, 10);
  EXPECT_EQ(classify_from(far), ProblemScenario::None);
}

TEST(ProblemScenarios, OvertakeCutWhileTheEgoIsHalfWayOver) {
  // The ego started to overtake to the left a step ago (on the line 1|2, index 2); the car that
  // was in front of it in lane 1 now moves left too.
  test::Snapshot b, a;
  b.add(100, 2, 25, -test::kHalfLane);
  b.add(108, 1, 20);
  a.add(125, 2, 25);
  a.add(128, 2, 20, -test::kHalfLane);
  EXPECT_EQ(classify(b, a, 1), ProblemScenario::OvertakeCut);
  // The same, but the car in front moves right: not the scenario.
  a.states[1] = {128, 0, 20, +test::kHalfLane};
  EXPECT_EQ(classify(b, a, 1), ProblemScenario::None);
}

TEST(ProblemScenarios, OuterLanesNearMisses) {
  EXPECT_EQ(outer(0, 1, 2, 1, 6.5), ProblemScenario::None);  // too far apart
  EXPECT_EQ(outer(0, 1, 2, 2, 3.0), ProblemScenario::None);  // only the ego moves
  EXPECT_EQ(outer(1, 2, 2, 1, 3.0), ProblemScenario::None);  // a lane swap, not both outer
  EXPECT_EQ(outer(0, 0, 2, 1, 3.0), ProblemScenario::None);  // only the other car moves
}

TEST(ProblemScenarios, OuterLanesAcrossTheRingSeam) {
  test::Snapshot b, a;
  b.add(498, 0, 20);
  b.add(2, 2, 20);  // 4 m ahead across s = 0
  a.add(18, 1, 20);
  a.add(22, 1, 20);
  EXPECT_EQ(classify(b, a, 1), ProblemScenario::OuterLanesIntoMiddle);
}

// Ego at 100 in lane 1 behind a car at 100 + gap + kCar; ego moves by ego_move, the car by
// car_move.
ProblemScenario overtake(double gap, int ego_move, int car_move) {
  test::Snapshot b, a;
  b.add(100, 1, 25);
  b.add(100 + kCar + gap, 1, 20);
  a.add(125, 1 + ego_move, 25);
  a.add(120 + kCar + gap, 1 + car_move, 20);
  return classify(b, a, 1);
}

TEST(ProblemScenarios, OvertakeWhileTheCarInFrontMovesTheSameWay) {
  EXPECT_EQ(overtake(3, +1, +1), ProblemScenario::OvertakeCut);
  EXPECT_EQ(overtake(3, -1, -1), ProblemScenario::OvertakeCut);
  EXPECT_EQ(overtake(100, +1, +1), ProblemScenario::OvertakeCut);  // the threshold
}

TEST(ProblemScenarios, OvertakeNearMisses) {
  EXPECT_EQ(overtake(3, +1, -1), ProblemScenario::None);    // opposite directions
  EXPECT_EQ(overtake(3, 0, +1), ProblemScenario::None);     // the ego keeps its lane
  EXPECT_EQ(overtake(3, +1, 0), ProblemScenario::None);     // the car keeps its lane
  EXPECT_EQ(overtake(101, +1, +1), ProblemScenario::None);  // beyond the range: no car in front
}

TEST(ProblemScenarios, OnlyTheNearestCarAheadIsTheCarInFront) {
  test::Snapshot b, a;
  b.add(100, 1, 25);
  b.add(110, 1, 20);  // the car in front
  b.add(130, 1, 20);  // further ahead, changes lane with the ego
  a.add(125, 2, 25);
  a.add(130, 1, 20);
  a.add(150, 2, 20);
  EXPECT_EQ(classify(b, a, 2), ProblemScenario::None);
  EXPECT_EQ(classify(b, a, 1), ProblemScenario::None);  // it kept its lane
}

TEST(ProblemScenarios, OfTwoCarsLevelInFrontTheLowestIndexIsTheCarInFront) {
  test::Snapshot b, a;
  b.add(100, 1, 25);
  b.add(110, 1, 20);
  b.add(110, 1, 20);  // level with car 1 (both overlapping: only the tie rule matters here)
  a.add(125, 2, 25);
  a.add(130, 2, 20);
  a.add(130, 2, 20);
  EXPECT_EQ(classify(b, a, 1), ProblemScenario::OvertakeCut);
  EXPECT_EQ(classify(b, a, 2), ProblemScenario::None);
}

TEST(ProblemScenarios, Names) {
  EXPECT_EQ(problem_scenario_name(ProblemScenario::None), "none");
  EXPECT_EQ(problem_scenario_name(ProblemScenario::OuterLanesIntoMiddle),
            "outer_lanes_into_middle");
  EXPECT_EQ(problem_scenario_name(ProblemScenario::OvertakeCut), "overtake_cut");
}

// What the safety add-on sees at the decision step (issue 20): the ego (0) changing from
// `origin` in `direction`, the other cars as they are.
ProblemScenario starting(const test::Snapshot& s, int origin, int direction) {
  return problem_scenario_starting(s.states, s.active, 0, origin, direction, test::ring3(), kCar,
                                   {.same_position_m = 6.0, .front_range_m = 100});
}

TEST(ProblemScenarioStarting, TheOtherOuterLanesCarOnItsLineIntoTheMiddleAcrossTheSeam) {
  test::Snapshot s;
  s.add(498, 1, 20, -test::kHalfLane);  // the ego on the line, from lane 0 into lane 1
  s.add(2, 1, 20, test::kHalfLane);     // 4 m ahead across s = 0, from lane 2 into lane 1
  EXPECT_EQ(starting(s, 0, 1), ProblemScenario::OuterLanesIntoMiddle);
  // Not yet moving (at its lane centre), or moving away from the middle: nothing.
  s.states[1] = {2, 2, 20, 0};
  EXPECT_EQ(starting(s, 0, 1), ProblemScenario::None);
  // The ego from the middle lane: not an outer pair.
  s.states[1] = {2, 1, 20, test::kHalfLane};
  EXPECT_EQ(starting(s, 1, 1), ProblemScenario::None);
}

TEST(ProblemScenarioStarting, TheCarInFrontOfTheOriginMovingTheSameWay) {
  test::Snapshot s;
  s.add(100, 1, 25);                    // the ego at its lane centre, about to start left
  s.add(120, 2, 20, -test::kHalfLane);  // in front, on the line from lane 1 into lane 2
  EXPECT_EQ(starting(s, 1, 1), ProblemScenario::OvertakeCut);
  EXPECT_EQ(starting(s, 1, -1), ProblemScenario::None);  // the ego moving the other way
  // A nearer car in front that is not changing is the car in front: nothing.
  s.add(110, 1, 20);
  EXPECT_EQ(starting(s, 1, 1), ProblemScenario::None);
}

}  // namespace
}  // namespace ecosim
