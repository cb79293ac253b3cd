#pragma once
// The paper's two problem scenarios of an ego collision (spec section 7, "w/ filter"), decided
// from the states at the start and the end of the fatal step. Each vehicle is judged by the lane
// change it makes in that step (under way at its start, or started in it) and the lane that change
// started from, so that manoeuvres overlapping in time are recognised (with changes of 2 s, two
// cars rarely start in the same step):
// (1) OuterLanesIntoMiddle: the ego and the other car started from the two outer lanes (right-most
//     and left-most), their front bumpers at most `same_position_m` apart along the ring when the
//     ego's change started (the paper's "in an almost parallel longitudinal position ...
//     simultaneously start to perform lane changes to the middle": with changes of 2 s the fatal
//     step can be the change's second, and the cars may have drawn apart or together by its
//     start; issue 32), and both move towards the middle lane in the step and overlap it at its
//     end;
// (2) OvertakeCut: the other car is the ego's car in front in the lane the ego's change started
//     from (the nearest vehicle ahead overlapping that lane at the start of the step, at most
//     `front_range_m` ahead, bumper to bumper, the lowest index on a tie) and both move sideways
//     in the same direction in the step.
// Everything else is None. A collision one step after the ego's change ended is not one of them.
// The thresholds are [chosen]: docs/results-schema.md states them.
#include <string_view>
#include <vector>

#include "traffic/traffic.hpp"

namespace ecosim {

enum class ProblemScenario { None, OuterLanesIntoMiddle, OvertakeCut };
std::string_view problem_scenario_name(
    ProblemScenario p);  // "none", "outer_lanes_into_middle", ...

struct ProblemScenarioThresholds {
  double same_position_m = 6.0;  // one car length: the footprints overlap or touch
  double front_range_m;          // the observation horizon: no car within it is no car in front
};

// `before`/`after`: every vehicle's state at the start and end of the step; `active`: vehicles in
// the simulation at the start. `ego` and `other` index them. `at_ego_change_start`: the states at
// the start of the step in which the ego's change under way began (`before` when it began in this
// step or none is under way).
ProblemScenario classify_problem_scenario(const std::vector<VehicleState>& before,
                                          const std::vector<VehicleState>& after,
                                          const std::vector<char>& active, int ego, int other,
                                          const RingRoad& road, double vehicle_length_m,
                                          const ProblemScenarioThresholds& t,
                                          const std::vector<VehicleState>& at_ego_change_start);
// The same with the change begun in this step (changes of one step).
inline ProblemScenario classify_problem_scenario(const std::vector<VehicleState>& before,
                                                 const std::vector<VehicleState>& after,
                                                 const std::vector<char>& active, int ego,
                                                 int other, const RingRoad& road,
                                                 double vehicle_length_m,
                                                 const ProblemScenarioThresholds& t) {
  return classify_problem_scenario(before, after, active, ego, other, road, vehicle_length_m, t,
                                   before);
}

// What the paper's safety add-on sees (section 1.5.2.2, issue 20): whether one of the two scenarios
// is starting for vehicle `self`, which makes (or is about to start) a lane change from lane
// `origin` in `direction` (+1 left, -1 right), judged on the states at the decision step alone,
// never on the future. The definitions are the classifier's, with the other car's move seen as a
// change under way (it is on a lane line: `changing_lane`), since a change it starts in the same
// step cannot be seen yet:
// (1) `origin` is an outer lane and the change heads for the middle one; another car is changing
//     from the other outer lane into the middle one, its front bumper at most `same_position_m`
//     from self's along the ring;
// (2) the car in front in `origin` (as in the classifier, within `front_range_m`) is changing lane
//     in `direction`.
ProblemScenario problem_scenario_starting(const std::vector<VehicleState>& states,
                                          const std::vector<char>& active, int self, int origin,
                                          int direction, const RingRoad& road,
                                          double vehicle_length_m,
                                          const ProblemScenarioThresholds& t);

}  // namespace ecosim
