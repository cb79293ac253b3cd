#pragma once
// What every driver's policy is: a choice of one of the seven actions from a discrete
// observation, within a mask. Stochastic policies draw from the episode's generator, so that
// an episode is reproducible from its seed.
#include <memory>
#include <string>

#include "driving/actions.hpp"
#include "driving/observation.hpp"
#include "util/rng.hpp"

namespace ecosim {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  // Observations it expects: 11 (level-k) or 13 (AV).
  virtual int observation_count() const { return kLevelKObservations; }
  // An allowed action (`mask` always allows Maintain).
  virtual Action act(const Observation& obs, ActionMask mask, Rng& rng) const = 0;
};

// Uniformly random over the allowed actions.
class UniformRandomPolicy final : public Policy {
 public:
  std::string name() const override { return "random"; }
  Action act(const Observation& obs, ActionMask mask, Rng& rng) const override;
};

// Always the same action, or Maintain when it is masked. For tests and baselines.
class ConstantPolicy final : public Policy {
 public:
  explicit ConstantPolicy(Action a) : action_(a) {}
  std::string name() const override;
  Action act(const Observation& obs, ActionMask mask, Rng& rng) const override;

 private:
  Action action_;
};

// Draws an action from probabilities p[0..6] restricted to the mask and renormalised; one uniform
// number per call. Falls back to Maintain when no allowed action has mass.
Action sample_masked(const float* p, ActionMask mask, Rng& rng);

}  // namespace ecosim
