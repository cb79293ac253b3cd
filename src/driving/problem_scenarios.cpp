#include "driving/problem_scenarios.hpp"

#include <cmath>
#include <cstddef>

namespace ecosim {

std::string_view problem_scenario_name(ProblemScenario p) {
  switch (p) {
    case ProblemScenario::None:
      return "none";
    case ProblemScenario::OuterLanesIntoMiddle:
      return "outer_lanes_into_middle";
    case ProblemScenario::OvertakeCut:
      return "overtake_cut";
  }
  return "unknown";
}

namespace {

// The nearest active vehicle ahead of `i` in its lane at the start of the step, by bumper gap,
// within `range_m`; -1 if none.
int car_in_front(const std::vector<VehicleState>& before, const std::vector<char>& active, int i,
                 const RingRoad& road, double vehicle_length_m, double range_m) {
  int best = -1;
  double best_gap = 0;
  for (std::size_t j = 0; j < before.size(); ++j) {
    if (static_cast<int>(j) == i || !active[j] || before[j].lane != before[i].lane) continue;
    // Centre of j ahead of centre of i, then the gap between j's rear and i's front bumper.
    const double ahead = wrap_ring(before[j].s - before[i].s, road.circumference_m);
    if (ahead <= 0) continue;
    const double gap = ahead - vehicle_length_m;
    if (gap <= range_m && (best < 0 || gap < best_gap)) {
      best_gap = gap;
      best = static_cast<int>(j);
    }
  }
  return best;
}

}  // namespace

ProblemScenario classify_problem_scenario(const std::vector<VehicleState>& before,
                                          const std::vector<VehicleState>& after,
                                          const std::vector<char>& active, int ego, int other,
                                          const RingRoad& road, double vehicle_length_m,
                                          const ProblemScenarioThresholds& t) {
  const VehicleState& e0 = before[ego];
  const VehicleState& e1 = after[ego];
  const VehicleState& o0 = before[other];
  const VehicleState& o1 = after[other];
  const int right = 0, left = road.lanes - 1, middle = road.lanes / 2;
  // (1) needs a middle lane between two outer ones: an odd lane count of at least 3.
  if (road.lanes >= 3 && road.lanes % 2 == 1) {
    const bool outer_pair =
        (e0.lane == right && o0.lane == left) || (e0.lane == left && o0.lane == right);
    const double apart = std::abs(ring_delta(e0.s, o0.s, road.circumference_m));
    if (outer_pair && e1.lane == middle && o1.lane == middle && apart <= t.same_position_m) {
      return ProblemScenario::OuterLanesIntoMiddle;
    }
  }
  // (2)
  const int ego_move = e1.lane - e0.lane;
  const int other_move = o1.lane - o0.lane;
  if (ego_move != 0 && ego_move == other_move &&
      car_in_front(before, active, ego, road, vehicle_length_m, t.front_range_m) == other) {
    return ProblemScenario::OvertakeCut;
  }
  return ProblemScenario::None;
}

}  // namespace ecosim
