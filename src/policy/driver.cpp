#include "policy/driver.hpp"

#include <algorithm>
#include <limits>

namespace ecosim {

Observation driver_observation(const DriverView& v, bool av, int count) {
  Observation o =
      av ? observe_av(v.scan, v.self.lane, v.lanes, v.self.speed, v.soc_pct, v.observation)
         : observe_level_k(v.scan, v.self.lane, v.lanes, v.observation);
  o.count = count;
  return o;
}

DriverCommand PolicyDriver::decide(const DriverView& v, Rng& rng) {
  const Observation obs = driver_observation(v, ego_, policy_->observation_count());
  // act() draws exactly what choose() would, without the probability.
  const PolicyChoice c =
      ego_ ? policy_->choose(obs, v.mask, rng)
           : PolicyChoice{policy_->act(obs, v.mask, rng), std::numeric_limits<double>::quiet_NaN()};
  return action_command(v, c.action, obs, c.probability, c.source);
}

DriverCommand action_command(const DriverView& v, Action a, const Observation& observed,
                             double probability, PolicySource source) {
  return {commanded_speed(v.self.speed, a, v.kinematics),
          commanded_lane(v.self.lane, a),
          a,
          -1,
          static_cast<std::int64_t>(observed.index()),
          probability,
          source};
}

DriverCommand FsmDriver::decide(const DriverView& v, Rng&) {
  const Kinematics& k = v.kinematics;
  const FsmDecision d =
      fsm_.decide(v.scan, v.self.speed, v.self.lane, v.lanes, k, other_lane(v.self));
  DriverCommand c{
      std::clamp(v.self.speed + d.accel_mps2 * k.dt_s, k.speed_min_mps, k.speed_max_mps),
      v.self.lane + d.lane_change, d.nearest, static_cast<int>(d.mode), -1};
  c.fsm = d.trace;
  return c;
}

}  // namespace ecosim
