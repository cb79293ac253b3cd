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

// The nearest active vehicle ahead of `i` in `lane` (its footprint overlapping it) at the start of
// the step, by bumper gap, within `range_m`; -1 if none.
int car_in_front(const std::vector<VehicleState>& before, const std::vector<char>& active, int i,
                 int lane, const RingRoad& road, double vehicle_length_m, double range_m) {
  int best = -1;
  double best_gap = 0;
  for (std::size_t j = 0; j < before.size(); ++j) {
    if (static_cast<int>(j) == i || !active[j] || !overlaps_lane(before[j], lane)) continue;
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

// The lane a vehicle's manoeuvre started from: the one a change under way came from, else its lane.
int origin_of(const VehicleState& v) { return changing_lane(v) ? other_lane(v) : v.lane; }

// The direction the vehicle moved sideways in the step: +1 left, -1 right, 0 none.
int sideways(const VehicleState& before, const VehicleState& after, double lane_width_m) {
  const double dy =
      lateral_position_m(after, lane_width_m) - lateral_position_m(before, lane_width_m);
  return dy > 0 ? 1 : dy < 0 ? -1 : 0;
}

}  // namespace

// Manoeuvres that overlap in time: each vehicle is judged by the change it is making in the fatal
// step (under way at its start, or started in it), from the lane that change started from.
ProblemScenario classify_problem_scenario(const std::vector<VehicleState>& before,
                                          const std::vector<VehicleState>& after,
                                          const std::vector<char>& active, int ego, int other,
                                          const RingRoad& road, double vehicle_length_m,
                                          const ProblemScenarioThresholds& t,
                                          const std::vector<VehicleState>& at_ego_change_start) {
  const VehicleState& e0 = before[static_cast<std::size_t>(ego)];
  const VehicleState& e1 = after[static_cast<std::size_t>(ego)];
  const VehicleState& o0 = before[static_cast<std::size_t>(other)];
  const VehicleState& o1 = after[static_cast<std::size_t>(other)];
  const int ego_move = sideways(e0, e1, road.lane_width_m);
  const int other_move = sideways(o0, o1, road.lane_width_m);
  const int e_from = origin_of(e0), o_from = origin_of(o0);
  const int right = 0, left = road.lanes - 1, middle = road.lanes / 2;
  // (1) needs a middle lane between two outer ones: an odd lane count of at least 3.
  if (road.lanes >= 3 && road.lanes % 2 == 1) {
    const bool outer_pair =
        (e_from == right && o_from == left) || (e_from == left && o_from == right);
    const bool into_middle = ego_move == (middle > e_from ? 1 : -1) &&
                             other_move == (middle > o_from ? 1 : -1) &&
                             overlaps_lane(e1, middle) && overlaps_lane(o1, middle);
    const double apart = std::abs(ring_delta(at_ego_change_start[static_cast<std::size_t>(ego)].s,
                                             at_ego_change_start[static_cast<std::size_t>(other)].s,
                                             road.circumference_m));
    if (outer_pair && into_middle && apart <= t.same_position_m) {
      return ProblemScenario::OuterLanesIntoMiddle;
    }
  }
  // (2)
  if (ego_move != 0 && ego_move == other_move &&
      car_in_front(before, active, ego, e_from, road, vehicle_length_m, t.front_range_m) == other) {
    return ProblemScenario::OvertakeCut;
  }
  return ProblemScenario::None;
}

namespace {

// The direction of a change under way: towards its target (`lane`) from the lane it left.
int change_direction(const VehicleState& v) { return v.lateral_m > 0 ? -1 : 1; }

}  // namespace

ProblemScenario problem_scenario_starting(const std::vector<VehicleState>& states,
                                          const std::vector<char>& active, int self, int origin,
                                          int direction, const RingRoad& road,
                                          double vehicle_length_m,
                                          const ProblemScenarioThresholds& t) {
  const VehicleState& e = states[static_cast<std::size_t>(self)];
  const int right = 0, left = road.lanes - 1, middle = road.lanes / 2;
  if (road.lanes >= 3 && road.lanes % 2 == 1 && (origin == right || origin == left) &&
      origin + direction == middle) {
    const int opposite = origin == right ? left : right;
    for (std::size_t j = 0; j < states.size(); ++j) {
      if (static_cast<int>(j) == self || !active[j]) continue;
      const VehicleState& o = states[j];
      if (changing_lane(o) && other_lane(o) == opposite && o.lane == middle &&
          std::abs(ring_delta(e.s, o.s, road.circumference_m)) <= t.same_position_m) {
        return ProblemScenario::OuterLanesIntoMiddle;
      }
    }
  }
  const int front =
      car_in_front(states, active, self, origin, road, vehicle_length_m, t.front_range_m);
  if (front >= 0) {
    const VehicleState& f = states[static_cast<std::size_t>(front)];
    if (changing_lane(f) && change_direction(f) == direction) return ProblemScenario::OvertakeCut;
  }
  return ProblemScenario::None;
}

}  // namespace ecosim
