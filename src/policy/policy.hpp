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

// Uniformly random over the seven actions, under the rule below: a drawn action that is not
// allowed is carried out as Maintain.
class UniformRandomPolicy final : public Policy {
 public:
  std::string name() const override { return "random"; }
  Action act(const Observation& obs, ActionMask mask, Rng& rng) const override;
  PolicyChoice choose(const Observation& obs, ActionMask mask, Rng& rng) const override;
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

// The one rule for every driver (spec section 2): an action is drawn from the policy's own
// probabilities over all seven actions, and a drawn action that is not allowed is not carried out:
// the vehicle keeps its speed and lane (what a saturated speed command does), so it counts as
// Maintain. The probabilities are never renormalised over the mask: where the preferred action is
// masked, what is left is near-zero mass, and a draw from it is noise (issue 18).
//
// What was carried out: `drawn` if the mask allows it, else Maintain.
inline Action carried_out(Action drawn, ActionMask mask) {
  return mask.allowed(drawn) ? drawn : Action::Maintain;
}
// Draws from p[0..6] (non-negative, positive sum; not necessarily normalised) with one uniform
// number and returns what is carried out.
Action sample_carried_out(const float* p, ActionMask mask, Rng& rng);
// The probability that sample_carried_out carries out `a`: p[a] / sum(p) for an allowed action
// other than Maintain, 0 for one not allowed, and for Maintain its own mass plus every masked
// action's.
double carried_out_probability(const float* p, ActionMask mask, Action a);

}  // namespace ecosim
