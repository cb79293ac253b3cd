#pragma once
// Algorithm 1 of the paper: the ego is the only learner, every other car runs its fixed policy;
// 200-s episodes end early on an ego collision; afterwards states visited fewer than n times are
// left out of the policy file, so that they get the level-0 policy.
#include <cstdint>
#include <functional>
#include <string>

#include "training/training_config.hpp"

namespace ecosim {

struct TrainingOptions {
  bool restart = false;  // ignore an existing checkpoint
  std::string command_line;
  std::function<void(int done, int total)> progress;  // after every episode
};

struct TrainingSummary {
  std::int64_t run_id = 0;
  int episodes = 0;
  int episodes_this_call = 0;
  std::uint64_t steps = 0;
  std::uint64_t steps_this_call = 0;
  double wall_s = 0;  // of this call
  std::size_t states_visited = 0;
  std::size_t states_kept = 0;  // visited at least min_visits times
  double average_reward = 0;
  bool resumed = false;
};

TrainingSummary train(const TrainingConfig& config, const TrainingOptions& options);

}  // namespace ecosim
