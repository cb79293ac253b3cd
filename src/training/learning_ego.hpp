#pragma once
// The ego while it learns (Algorithm 1): it drives with the learner's current policy pi and
// updates the learner with the reward of each of its decisions. The learner lives here and is
// changed only through this object: as a Driver it reads pi, as an EpisodeSink it learns.
#include "episode/episode_sink.hpp"
#include "policy/driver.hpp"
#include "rl/jaakkola_learner.hpp"

namespace ecosim {

class LearningEgo final : public Driver, public EpisodeSink {
 public:
  // `observations`: 11 (level-k, AV w/o e) or 13 (AV w/ e).
  LearningEgo(const JaakkolaParams& params, int observations)
      : learner_(params), observations_(observations) {}

  void begin_episode() override { learner_.begin_episode(); }  // resets every trace
  DriverCommand decide(const DriverView& v, Rng& rng) override;
  void on_ego_decision(const EgoDecision& d) override;
  void on_episode(const EpisodeResult&) override {}

  const JaakkolaLearner& learner() const { return learner_; }
  JaakkolaLearner& learner_for_checkpoint() { return learner_; }

 private:
  JaakkolaLearner learner_;
  int observations_;
};

}  // namespace ecosim
