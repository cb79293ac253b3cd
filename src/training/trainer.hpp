#pragma once
// Algorithm 1 of the paper: the ego is the only learner, every other car runs its fixed policy;
// 200-s episodes end early on an ego collision; afterwards states visited fewer than n times are
// left out of the policy file, so that they get the level-0 policy. The episodes run in the one
// episode loop (src/episode) on whatever Traffic the caller supplies: SUMO for `ecosim train`,
// FakeTraffic in tests.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "plan/plan.hpp"
#include "traffic/traffic.hpp"
#include "training/training_config.hpp"

namespace ecosim {

struct TrainingOptions {
  bool restart = false;                               // ignore an existing checkpoint
  std::function<void(int done, int total)> progress;  // after every episode
  // Made only if there are episodes to run.
  TrafficFactory make_traffic;
  // Once true (Ctrl-C, SIGTERM), the training stops at the end of the learning-curve block in
  // progress and writes a checkpoint there; rerunning resumes from it.
  const std::atomic<bool>* interrupt = nullptr;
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
  bool interrupted = false;     // stopped at a checkpoint before `episodes`; no policy file written
  int checkpoint_episodes = 0;  // where the interrupted training's checkpoint is
};

// The plan of a training configuration (`episodes` overridden if given).
// `sumo_version`: the simulator's, for the run row (none: a training without SUMO, as in tests).
Plan make_training_plan(const TrainingConfig& config, const ConfigOverrides& overrides,
                        const std::string& command_line, std::optional<std::string> sumo_version);

TrainingSummary train(const Plan& plan, const TrainingConfig& config,
                      const TrainingOptions& options);

}  // namespace ecosim
