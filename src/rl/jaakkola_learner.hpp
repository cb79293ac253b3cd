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
//  - Jaakkola et al.'s correction of V and Q for changes of Rbar (`rbar_correction`): V(o) is
//    S(o) - M(o) Rbar_t, with M(o) the trace mass V has accumulated (the sum of the beta each
//    reward entered with, each scaled as V was); while a trace is dead M is constant, so the
//    correction since the entry was last touched is exactly M times the change of Rbar, applied
//    when it is next touched (and on reading). The same for Q with M(o, a).
//  - The policy step (1.29) (`policy_step`): at the visited observation only, or at every
//    observation each step; the latter lazily: between touches an entry's values, hence its greedy
//    action, do not change (without the Rbar correction; with it, the greedy action of the last
//    touch is used until the next), so n pending steps are one step with weight (1 - eps)^n.
//  - The greedy action (1.30) (`greedy_set`): argmax of Q(o, a) - V(o) among the actions tried in
//    o, or over all seven with Q = 0 for those never tried (ties: lowest index).
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "driving/actions.hpp"

namespace ecosim {

enum class PolicyStep : std::uint8_t { Visited, All };
enum class GreedySet : std::uint8_t { Tried, All };

struct JaakkolaParams {
  double epsilon = 0.01;                         // learning rate of the policy step (1.29) [chosen]
  double gamma0 = 0.9;                           // gamma_t at t = 0 [chosen]
  double gamma_tau_steps = 1.0e6;                // steps until 1 - gamma_t has halved [chosen]
  double trace_threshold = 1e-4;                 // [chosen], on beta * K
  bool rbar_correction = false;                  // [chosen]
  PolicyStep policy_step = PolicyStep::Visited;  // [chosen]
  GreedySet greedy_set = GreedySet::Tried;       // [chosen]
};

class JaakkolaLearner {
 public:
  struct Entry {
    double v = 0, beta = 0;
    std::uint64_t k = 0;
    std::array<double, kActionCount> q{}, beta_a{};
    std::array<std::uint64_t, kActionCount> k_a{};
    std::array<float, kActionCount> pi;  // starts uniform [paper, Algorithm 1]
    // Rbar correction: trace masses of V and Q, and the Rbar the stored V and Q refer to.
    double m = 0, rbar_at = 0;
    std::array<double, kActionCount> m_a{};
    // Policy step at every observation: steps 1..t_pi are in pi; later ones, until the entry is
    // next touched, move pi towards `greedy` (-1: none, pi stays).
    std::uint64_t t_pi = 0;
    std::int8_t greedy = -1;
    bool live = false;
    Entry() { pi.fill(1.0f / kActionCount); }
  };

  explicit JaakkolaLearner(JaakkolaParams p = {}) : p_(p) {}

  // pi_t(o, .), with every policy step up to the last update applied.
  std::array<float, kActionCount> policy(std::uint32_t o) const;
  // V(o) and Q(o, a) with respect to the current Rbar (0 for an observation never seen).
  double value(std::uint32_t o) const;
  double action_value(std::uint32_t o, Action a) const;
  void begin_episode();  // resets every trace
  // One step (1.25)-(1.30): the action taken at observation o and the reward it earned.
  void update(std::uint32_t o, Action a, double reward);

  double gamma(std::uint64_t t) const;
  double average_reward() const { return t_ == 0 ? 0.0 : reward_sum_ / static_cast<double>(t_); }
  std::uint64_t steps() const { return t_; }
  std::size_t live_traces() const { return live_.size(); }
  const std::unordered_map<std::uint32_t, Entry>& table() const { return table_; }
  const JaakkolaParams& params() const { return p_; }

  // The greedy action (1.30) of an entry, -1 if the greedy set is empty.
  int greedy_action(const Entry& e) const;

  // For checkpoints: everything but the traces (which are zero at an episode start).
  void restore(std::uint64_t t, double reward_sum, std::unordered_map<std::uint32_t, Entry> table);
  double reward_sum() const { return reward_sum_; }

 private:
  void bring_up_to_date(Entry& e, double rbar);  // Rbar correction and pending policy steps
  void step_policy(Entry& e);                    // step t_ at an entry touched at t_
  bool decay_traces(Entry& e, bool visited, std::size_t a_t, double g, double delta) const;

  JaakkolaParams p_;
  std::unordered_map<std::uint32_t, Entry> table_;
  std::vector<std::uint32_t> live_;  // observations with a non-zero state or pair trace
  std::vector<Entry*> touched_;      // this step's (PolicyStep::All), reused
  double reward_sum_ = 0;
  std::uint64_t t_ = 0;
};

}  // namespace ecosim
