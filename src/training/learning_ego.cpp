#include "training/learning_ego.hpp"

namespace ecosim {

DriverCommand LearningEgo::decide(const DriverView& v, Rng& rng) {
  const Observation obs = driver_observation(v, true, observations_);
  const std::uint32_t o = obs.index();
  const auto pi = learner_.policy(o);
  const Action a = sample_carried_out(pi.data(), v.mask, rng);
  return {commanded_speed(v.self.speed, a, v.kinematics),
          commanded_lane(v.self.lane, a),
          a,
          -1,
          static_cast<std::int64_t>(o),
          carried_out_probability(pi.data(), v.mask, a)};
}

void LearningEgo::on_ego_decision(const EgoDecision& d) {
  learner_.update(static_cast<std::uint32_t>(d.observed), d.action, d.reward.total);
}

}  // namespace ecosim
