#pragma once
// The paper's two problem scenarios of an ego collision (spec section 7, "w/ filter"), decided
// from the states at the start and the end of the fatal step:
// (1) OuterLanesIntoMiddle: the ego and the other car start in the two outer lanes (right-most
//     and left-most) with their front bumpers at most `same_position_m` apart along the ring, and
//     both end the step in the middle lane;
// (2) OvertakeCut: the other car is the ego's car in front at the start (the nearest vehicle ahead
//     in the ego's lane, at most `front_range_m` ahead, bumper to bumper, the lowest index on a
//     tie, as scan_neighbours chooses its front neighbour) and both change lane in the same
//     direction in the step.
// Everything else is None. The thresholds are [chosen]: docs/results-schema.md states them.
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
// the simulation at the start. `ego` and `other` index them.
ProblemScenario classify_problem_scenario(const std::vector<VehicleState>& before,
                                          const std::vector<VehicleState>& after,
                                          const std::vector<char>& active, int ego, int other,
                                          const RingRoad& road, double vehicle_length_m,
                                          const ProblemScenarioThresholds& t);

}  // namespace ecosim
