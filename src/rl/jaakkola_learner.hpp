#pragma once
// Jaakkola, Singh and Jordan's reinforcement learning for POMDPs (NIPS 7, 1995), as summarised in
// the paper's eqs 1.25-1.30 and spec section 6. Tabular over discrete observations o and pairs
// (o, a): state values V(o), action values Q(o, a), visit counts K, eligibility traces beta and the
// stochastic policy pi(o, .); rewards enter as R_t - Rbar with Rbar the mean of all past rewards.
//
// Choices [chosen, documented in docs/training.md]:
//  - gamma_t = 1 - (1 - gamma0) tau / (tau + t): rises from gamma0 to 1.
//  - A trace whose weight relative to its visits, beta K, falls below `trace_threshold` is set to 0
//    and the observation leaves the live list (right after a visit beta is about 1/K, so beta K is
//    the decay since the last visit); all traces are reset at each episode start. The cost of a
//    step is O(live traces), never O(|O|).
//  - The policy step (1.29) is applied at the observation visited at t only, towards the action
//    with the largest Q(o, a) - V(o) among the actions tried in o (ties: lowest index).
//  - Jaakkola et al.'s correction of V and Q for changes of Rbar is not applied (it would touch
//    every visited entry at every step); see docs/training.md.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "driving/actions.hpp"

namespace ecosim {

struct JaakkolaParams {
  double epsilon = 0.01;           // learning rate of the policy step (1.29) [chosen]
  double gamma0 = 0.9;             // gamma_t at t = 0 [chosen]
  double gamma_tau_steps = 1.0e6;  // steps until 1 - gamma_t has halved [chosen]
  double trace_threshold = 1e-4;   // [chosen], on beta * K
};

class JaakkolaLearner {
 public:
  struct Entry {
    double v = 0, beta = 0;
    std::uint64_t k = 0;
    std::array<double, kActionCount> q{}, beta_a{};
    std::array<std::uint64_t, kActionCount> k_a{};
    std::array<float, kActionCount> pi;  // starts uniform [paper, Algorithm 1]
    bool live = false;
    Entry() { pi.fill(1.0f / kActionCount); }
  };

  explicit JaakkolaLearner(JaakkolaParams p = {}) : p_(p) {}

  // pi(o, .): uniform for an observation never seen.
  const std::array<float, kActionCount>& policy(std::uint32_t o) const;
  void begin_episode();  // resets every trace
  // One step (1.25)-(1.30): the action taken at observation o and the reward it earned.
  void update(std::uint32_t o, Action a, double reward);

  double gamma(std::uint64_t t) const;
  double average_reward() const { return t_ == 0 ? 0.0 : reward_sum_ / static_cast<double>(t_); }
  std::uint64_t steps() const { return t_; }
  std::size_t live_traces() const { return live_.size(); }
  const std::unordered_map<std::uint32_t, Entry>& table() const { return table_; }
  const JaakkolaParams& params() const { return p_; }

  // For checkpoints: everything but the traces (which are zero at an episode start).
  void restore(std::uint64_t t, double reward_sum, std::unordered_map<std::uint32_t, Entry> table);
  double reward_sum() const { return reward_sum_; }

 private:
  JaakkolaParams p_;
  std::unordered_map<std::uint32_t, Entry> table_;
  std::vector<std::uint32_t> live_;  // observations with a non-zero state or pair trace
  double reward_sum_ = 0;
  std::uint64_t t_ = 0;
};

}  // namespace ecosim
