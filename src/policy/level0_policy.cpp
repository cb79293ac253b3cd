#include "policy/level0_policy.hpp"

namespace ecosim {

Action level0_action(const Observation& obs) {
  const RangeCat r = obs.range(Neighbour::Front);
  const RateCat q = obs.rate(Neighbour::Front);
  if (r == RangeCat::Close && q == RateCat::Approaching) return Action::HardDecelerate;
  if ((r == RangeCat::Close && q == RateCat::Stable) ||
      (r == RangeCat::Nominal && q == RateCat::Approaching)) {
    return Action::Decelerate;
  }
  return Action::Maintain;
}

Action Level0Policy::act(const Observation& obs, ActionMask mask, Rng&) const {
  const Action a = level0_action(obs);
  return mask.allowed(a) ? a : Action::Maintain;
}

}  // namespace ecosim
