#pragma once
// Where the episode loop sends what happens: every ego decision as it is taken (a learner updates
// on it) and every finished episode (the results database stores it, a trainer keeps statistics).
#include <cstdint>
#include <vector>

#include "driving/actions.hpp"
#include "driving/reward.hpp"
#include "episode/episode_result.hpp"

namespace ecosim {

struct Plan;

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

// Where a job's episodes go, group by group (a run has one group, a campaign one per cell): the
// episode work asks for a group's sink with the plan it runs that group with, before its episodes.
// The sink returned is valid until the next of_group call and refers to `plan`, which must outlive
// its use.
// The results layer provides the one that stores them (results_sink.hpp).
class GroupSinks {
 public:
  virtual ~GroupSinks() = default;
  virtual EpisodeSink& of_group(int group, const Plan& plan) = 0;
};

}  // namespace ecosim
