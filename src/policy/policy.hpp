#pragma once
// What every driver's policy is: a choice of one of the seven actions from a discrete
// observation, within a mask. Stochastic policies draw from the episode's generator, so that
// an episode is reproducible from its seed.
#include <cstdint>
#include <memory>
#include <string>

#include "driving/actions.hpp"
#include "driving/observation.hpp"
#include "util/rng.hpp"

namespace ecosim {

// Where a tabular policy's choice came from: its own row for the observation, or the fallback
// (level-0) for an observation it has no row for. None for the other policies.
enum class PolicySource : std::uint8_t { None, Kept, Fallback };

struct PolicyChoice {
  Action action;
  double probability;  // of `action` given the observation and mask; NaN if not known
  PolicySource source = PolicySource::None;
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  // Observations it expects: 11 (level-k) or 13 (AV).
  virtual int observation_count() const { return kLevelKObservations; }
  // An allowed action (`mask` always allows Maintain).
  virtual Action act(const Observation& obs, ActionMask mask, Rng& rng) const = 0;
  // act() with what the results record of the choice; draws exactly what act() draws. The
  // default: a deterministic policy (probability 1).
  virtual PolicyChoice choose(const Observation& obs, ActionMask mask, Rng& rng) const {
    return {act(obs, mask, rng), 1.0};
  }
};

// Uniformly random over the allowed actions.
class UniformRandomPolicy final : public Policy {
 public:
  std::string name() const override { return "random"; }
  Action act(const Observation& obs, ActionMask mask, Rng& rng) const override;
  PolicyChoice choose(const Observation& obs, ActionMask mask, Rng& rng) const override {
    return {act(obs, mask, rng), 1.0 / mask.count()};
  }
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
// The probability sample_masked gives `a`.
double masked_probability(const float* p, ActionMask mask, Action a);

}  // namespace ecosim
