#include "rl/jaakkola_learner.hpp"

#include <cmath>

namespace ecosim {
namespace {

const std::array<float, kActionCount> kUniform = JaakkolaLearner::Entry().pi;

// n pending policy steps (1.29) towards one greedy action: pi <- (1 - eps)^n pi + (1 - (1 - eps)^n)
// e_greedy, which is what n single steps give, to round-off.
void apply_pending(std::array<float, kActionCount>& pi, std::uint64_t n, int greedy, double eps) {
  if (n == 0 || greedy < 0) return;
  const double keep = std::pow(1.0 - eps, static_cast<double>(n));
  for (int a = 0; a < kActionCount; ++a) {
    auto& p = pi[static_cast<std::size_t>(a)];
    p = static_cast<float>(keep * p + (a == greedy ? 1.0 - keep : 0.0));
  }
}

// One policy step (1.29), in float as pi is stored.
void step_towards(std::array<float, kActionCount>& pi, int greedy, double epsilon) {
  if (greedy < 0) return;
  const auto eps = static_cast<float>(epsilon);
  for (int a = 0; a < kActionCount; ++a) {
    float& p = pi[static_cast<std::size_t>(a)];
    p = (1.0f - eps) * p + (a == greedy ? eps : 0.0f);
  }
}

}  // namespace

int JaakkolaLearner::greedy_action(const Entry& e) const {
  // argmax of Q - V equals argmax of Q: V(o) does not depend on a.
  int best = -1;
  for (int a = 0; a < kActionCount; ++a) {
    const auto i = static_cast<std::size_t>(a);
    if (p_.greedy_set == GreedySet::Tried && e.k_a[i] == 0) continue;
    if (best < 0 || e.q[i] > e.q[static_cast<std::size_t>(best)]) best = a;
  }
  return best;
}

std::array<float, kActionCount> JaakkolaLearner::policy(std::uint32_t o) const {
  const auto it = table_.find(o);
  if (p_.policy_step == PolicyStep::Visited) return it == table_.end() ? kUniform : it->second.pi;
  // Every observation is stepped every step, the never-seen ones too (from a fresh entry).
  const Entry fresh = [this] {
    Entry e;
    e.greedy = static_cast<std::int8_t>(greedy_action(e));
    return e;
  }();
  const Entry& e = it == table_.end() ? fresh : it->second;
  std::array<float, kActionCount> pi = e.pi;
  apply_pending(pi, t_ - e.t_pi, e.greedy, p_.epsilon);
  return pi;
}

double JaakkolaLearner::value(std::uint32_t o) const {
  const auto it = table_.find(o);
  if (it == table_.end()) return 0;
  const Entry& e = it->second;
  return p_.rbar_correction ? e.v - e.m * (average_reward() - e.rbar_at) : e.v;
}

double JaakkolaLearner::action_value(std::uint32_t o, Action a) const {
  const auto it = table_.find(o);
  if (it == table_.end()) return 0;
  const Entry& e = it->second;
  const auto i = static_cast<std::size_t>(a);
  return p_.rbar_correction ? e.q[i] - e.m_a[i] * (average_reward() - e.rbar_at) : e.q[i];
}

double JaakkolaLearner::gamma(std::uint64_t t) const {
  const double tau = p_.gamma_tau_steps;
  return 1.0 - (1.0 - p_.gamma0) * tau / (tau + static_cast<double>(t));
}

void JaakkolaLearner::begin_episode() {
  for (std::uint32_t o : live_) {
    Entry& e = table_[o];
    e.beta = 0;
    e.beta_a.fill(0);
    e.live = false;
  }
  live_.clear();
}

void JaakkolaLearner::bring_up_to_date(Entry& e, double rbar) {
  if (p_.rbar_correction) {
    const double d = rbar - e.rbar_at;
    if (d != 0) {
      e.v -= e.m * d;
      for (std::size_t a = 0; a < e.q.size(); ++a) e.q[a] -= e.m_a[a] * d;
    }
    e.rbar_at = rbar;
  }
  if (p_.policy_step == PolicyStep::All) {
    apply_pending(e.pi, t_ - 1 - e.t_pi, e.greedy, p_.epsilon);  // steps before this one
    e.t_pi = t_ - 1;
  }
}

void JaakkolaLearner::step_policy(Entry& e) {
  const int g = greedy_action(e);
  step_towards(e.pi, g, p_.epsilon);
  e.t_pi = t_;
  e.greedy = static_cast<std::int8_t>(g);
}

// One step of the traces and values of an entry with a live trace (1.25)-(1.28): `visited` is
// chi, whether it is the observation of this step, and a_t the action taken. Returns whether any
// of its traces is still live: a trace is dropped below the threshold, relative to the visit
// count (beta is about 1/K right after a visit, so a fixed threshold would drop the trace of every
// observation visited more than 1/threshold times at once).
bool JaakkolaLearner::decay_traces(Entry& e, bool visited, std::size_t a_t, double g,
                                   double delta) const {
  bool any = false;
  if (visited) {  // chi = 1
    const double w = 1.0 / static_cast<double>(e.k);
    e.beta = (1.0 - w) * g * e.beta + w;     // (1.25)
    e.v = (1.0 - w) * e.v + e.beta * delta;  // (1.26)
    e.m = (1.0 - w) * e.m + e.beta;
  } else {  // chi = 0
    e.beta *= g;
    e.v += e.beta * delta;
    e.m += e.beta;
  }
  if (e.beta * static_cast<double>(e.k) < p_.trace_threshold) {
    e.beta = 0;
  } else {
    any = true;
  }
  for (std::size_t a = 0; a < static_cast<std::size_t>(kActionCount); ++a) {
    const bool hit = visited && a == a_t;
    if (!hit && e.beta_a[a] == 0) continue;
    if (hit) {
      const double w = 1.0 / static_cast<double>(e.k_a[a]);
      e.beta_a[a] = (1.0 - w) * g * e.beta_a[a] + w;      // (1.27)
      e.q[a] = (1.0 - w) * e.q[a] + e.beta_a[a] * delta;  // (1.28)
      e.m_a[a] = (1.0 - w) * e.m_a[a] + e.beta_a[a];
    } else {
      e.beta_a[a] *= g;
      e.q[a] += e.beta_a[a] * delta;
      e.m_a[a] += e.beta_a[a];
    }
    if (e.beta_a[a] * static_cast<double>(e.k_a[a]) < p_.trace_threshold) {
      e.beta_a[a] = 0;
    } else {
      any = true;
    }
  }
  return any;
}

void JaakkolaLearner::update(std::uint32_t o_t, Action action, double reward) {
  ++t_;
  reward_sum_ += reward;
  const double rbar = average_reward();  // Rbar over R_1 .. R_t
  const double delta = reward - rbar;
  const double g = gamma(t_);
  const auto a_t = static_cast<std::size_t>(action);

  const auto [slot, fresh] = table_.try_emplace(o_t);
  Entry& visited = slot->second;
  if (fresh) {
    // Stepped every step since t = 0 like every observation (PolicyStep::All), from uniform.
    visited.greedy = static_cast<std::int8_t>(greedy_action(visited));
    visited.rbar_at = rbar;
  }
  ++visited.k;
  ++visited.k_a[a_t];
  if (!visited.live) {
    visited.live = true;
    live_.push_back(o_t);
  }

  touched_.clear();
  std::size_t keep = 0;
  for (std::size_t i = 0; i < live_.size(); ++i) {
    const std::uint32_t o = live_[i];
    Entry& e = o == o_t ? visited : table_.find(o)->second;
    bring_up_to_date(e, rbar);
    if (p_.policy_step == PolicyStep::All) touched_.push_back(&e);
    const bool any = decay_traces(e, o == o_t, a_t, g, delta);
    if (any) {
      live_[keep++] = o;
    } else {
      e.live = false;
    }
  }
  live_.resize(keep);

  // (1.29)-(1.30): move pi towards the greedy action, at the visited observation or at every
  // observation whose values changed (the others' pending steps are applied when next touched).
  if (p_.policy_step == PolicyStep::Visited) {
    step_towards(visited.pi, greedy_action(visited), p_.epsilon);
  } else {
    for (Entry* e : touched_) step_policy(*e);
  }
}

void JaakkolaLearner::restore(std::uint64_t t, double reward_sum,
                              std::unordered_map<std::uint32_t, Entry> table) {
  t_ = t;
  reward_sum_ = reward_sum;
  table_ = std::move(table);
  live_.clear();
  for (auto& [o, e] : table_) {
    e.beta = 0;
    e.beta_a.fill(0);
    e.live = false;
  }
}

}  // namespace ecosim
