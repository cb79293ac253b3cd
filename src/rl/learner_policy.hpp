#pragma once
// The learner's current policy pi as a Policy, so that the ego drives with it while it learns.
#include "policy/policy.hpp"
#include "rl/jaakkola_learner.hpp"

namespace ecosim {

class LearnerPolicy final : public Policy {
 public:
  LearnerPolicy(const JaakkolaLearner& learner, std::string name, int observations)
      : learner_(learner), name_(std::move(name)), observations_(observations) {}
  std::string name() const override { return name_; }
  int observation_count() const override { return observations_; }
  Action act(const Observation& obs, ActionMask mask, Rng& rng) const override {
    return sample_masked(learner_.policy(obs.index()).data(), mask, rng);
  }

 private:
  const JaakkolaLearner& learner_;
  std::string name_;
  int observations_;
};

}  // namespace ecosim
