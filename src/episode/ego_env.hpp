#pragma once
// The ego as an agent acting from outside the loop (the Python API's environment, issue 22): one
// episode at a time, one decision per step, on the one episode loop (EpisodeLoop::begin / step /
// finish), so an episode stepped here is the episode `ecosim run` runs for the same plan, seed and
// actions. Everything else (traffic, level-k drivers, powertrain, reward, collisions) is the
// loop's.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>

#include "episode/episode_loop.hpp"
#include "plan/plan.hpp"
#include "traffic/traffic.hpp"

namespace ecosim {

struct EgoStepResult {
  RewardComponents reward;  // what the action earned (reward.total is the paper's R)
  Action carried_out;       // the action given, or maintain if it was not allowed (spec section 2)
  bool terminated = false;  // the ego collided: the episode ends
  bool truncated = false;   // the episode's last step
};

class EgoEnv {
 public:
  // `traffic` and `plan` must outlive the environment. The ego's observation has
  // `observation_count` values (13, the AV's; 11, the level-k cars').
  EgoEnv(Traffic& traffic, const Plan& plan, int observation_count = kAvObservations);
  ~EgoEnv();
  EgoEnv(const EgoEnv&) = delete;
  EgoEnv& operator=(const EgoEnv&) = delete;

  // Starts episode k of the plan's seed (or of `seed`), drawn as `ecosim run` with that seed draws
  // it (Rng::for_stream(seed, k), draw_episode). An episode under way is dropped.
  void reset(int episode, std::optional<std::uint64_t> seed = std::nullopt);
  // What the ego sees before its next decision, and the actions allowed then (taken once after
  // each reset and step, whoever asks how often).
  const Observation& observation() const { return observation_; }
  // The same as numbers: for each neighbour (front, front-left, front-right, rear-left,
  // rear-right) its bumper gap in m and range rate in m/s (the horizon and 0 when none is within
  // it), then the lane (0 = right), the speed in m/s and the SOC in %.
  static constexpr int kContinuousValues = 13;
  const std::array<float, kContinuousValues>& continuous_observation() const { return continuous_; }
  ActionMask action_mask() const { return mask_; }
  // The stream the ego's driver decides with: the episode's (or, when the plan gives every vehicle
  // a stream of its own as `ecosim eval` does, the ego's). A policy acting for the ego draws its
  // action from it before step, as the ego's driver draws in `ecosim run` or `eval` (first in each
  // step), so the episode is the same. Throws Error before the first reset.
  Rng& rng();
  // Carries out `a` (maintain if it is not allowed) with every other vehicle's decision, and steps
  // the traffic. `probability` and `source` are recorded with the step (a policy's choice).
  // Throws Error if no episode is under way.
  EgoStepResult step(Action a, double probability = std::numeric_limits<double>::quiet_NaN(),
                     PolicySource source = PolicySource::None);
  // One step in which `driver` decides for the ego, inside the loop, from the view and stream the
  // ego's driver of `ecosim run` decides from: a driver that is not a policy over the seven
  // actions (the FSM commands speeds of its own) gives run's episodes too. Its episode begins at
  // its first step; `carried_out` is its action (the FSM's nearest of the seven).
  EgoStepResult step_with(Driver& driver);
  bool running() const { return running_; }
  int episode_index() const { return episode_; }
  // The episode so far: steps, reward sums, energy, distance, collisions, and the step rows when
  // the plan records every step.
  const EpisodeResult& episode() const { return loop_->current(); }
  // The ego's battery now (SOC, E_batt and distance so far), recorded steps or not.
  const BevState& battery() const { return loop_->battery(); }
  // Ends the episode (or the one that ended): its result, as `ecosim run` stores it.
  EpisodeResult finish();

 private:
  class ExternalEgo;
  class StepSink;
  void look();  // the ego's view of the state now into observation_, continuous_ and mask_
  EgoStepResult advance();  // the loop's step with the ego's driver set

  Traffic& traffic_;
  const Plan& plan_;
  int observation_count_;
  std::unique_ptr<ExternalEgo> ego_;
  std::unique_ptr<StepSink> sink_;
  std::unique_ptr<EpisodeLoop> loop_;
  Rng rng_{0};
  Observation observation_;
  std::array<float, kContinuousValues> continuous_{};
  ActionMask mask_ = ActionMask::all();
  int episode_ = -1;
  bool running_ = false;  // begun and not over
  bool begun_ = false;    // begun and not finished
};

}  // namespace ecosim
