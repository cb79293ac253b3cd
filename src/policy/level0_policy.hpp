#pragma once
// Level-0 driver (paper section 1.4.1; rule [chosen], spec section 4): never changes lane, never
// accelerates. From the front range and rate: close and approaching: hard decelerate; close and
// stable, or nominal and approaching: decelerate; otherwise maintain. A masked choice (at the
// lower speed bound) becomes maintain.
#include "policy/policy.hpp"

namespace ecosim {

Action level0_action(const Observation& obs);

class Level0Policy final : public Policy {
 public:
  explicit Level0Policy(int observations = kLevelKObservations) : observations_(observations) {}
  std::string name() const override { return "level0"; }
  int observation_count() const override { return observations_; }
  Action act(const Observation& obs, ActionMask mask, Rng& rng) const override;

 private:
  int observations_;
};

}  // namespace ecosim
