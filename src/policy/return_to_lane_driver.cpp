#include "policy/return_to_lane_driver.hpp"

#include <limits>

#include "util/errors.hpp"

namespace ecosim {

DriverCommand ReturnToLaneDriver::decide(const DriverView& v, Rng& rng) {
  DriverCommand c = inner_->decide(v, rng);
  if (v.scene == nullptr) throw Error("internal: the safety add-on needs the ego's scene");
  const SceneView& s = *v.scene;
  const bool under_way = changing_lane(v.self);
  const int origin = under_way ? other_lane(v.self) : v.self.lane;
  // No change starts, or the driver takes its change back itself (the FSM in its mode P).
  if (c.lane == origin) return c;
  const int direction = (under_way ? v.self.lane : c.lane) > origin ? 1 : -1;
  if (problem_scenario_starting(s.states, s.active, s.self, origin, direction, s.road,
                                s.vehicle_length_m, thresholds_) == ProblemScenario::None) {
    return c;
  }
  c.addon_abort = true;
  c.lane = origin;
  if (c.action == Action::MoveLeft || c.action == Action::MoveRight) {
    // The move is not carried out, and a move keeps the speed: what is recorded is maintain, as for
    // a masked move (part 1 of the world issue). Its probability is not that of the policy's draw.
    c.action = Action::Maintain;
    c.probability = std::numeric_limits<double>::quiet_NaN();
  }
  return c;
}

}  // namespace ecosim
