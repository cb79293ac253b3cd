#pragma once
// Where the episode loop sends what happens: every ego decision as it is taken (a learner updates
// on it) and every finished episode (the results database stores it, a trainer keeps statistics).
#include <cstdint>
#include <vector>

#include "driving/actions.hpp"
#include "driving/reward.hpp"
#include "episode/episode_result.hpp"

namespace ecosim {

struct EgoDecision {
  std::int64_t observed;  // the observation index the ego chose on, -1 if its driver has none
  Action action;
  const RewardComponents& reward;  // what the action earned
};

class EpisodeSink {
 public:
  virtual ~EpisodeSink() = default;
  // Per-step rows are kept in memory only if some sink wants them.
  virtual bool wants_steps() const { return false; }
  virtual void on_ego_decision(const EgoDecision&) {}
  virtual void on_episode(const EpisodeResult& result) = 0;
};

// Hands everything to each sink in turn, in the order given.
class SinkList final : public EpisodeSink {
 public:
  explicit SinkList(std::vector<EpisodeSink*> sinks) : sinks_(std::move(sinks)) {}
  bool wants_steps() const override;
  void on_ego_decision(const EgoDecision& d) override;
  void on_episode(const EpisodeResult& result) override;

 private:
  std::vector<EpisodeSink*> sinks_;
};

}  // namespace ecosim
