#include "rl/jaakkola_learner.hpp"

namespace ecosim {
namespace {

const std::array<float, kActionCount> kUniform = [] {
  std::array<float, kActionCount> u{};
  u.fill(1.0f / kActionCount);
  return u;
}();

}  // namespace

const std::array<float, kActionCount>& JaakkolaLearner::policy(std::uint32_t o) const {
  const auto it = table_.find(o);
  return it == table_.end() ? kUniform : it->second.pi;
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

void JaakkolaLearner::update(std::uint32_t o_t, Action action, double reward) {
  ++t_;
  reward_sum_ += reward;
  const double delta = reward - average_reward();  // R_t - Rbar, Rbar over R_1 .. R_t
  const double g = gamma(t_);
  const auto a_t = static_cast<std::size_t>(action);

  Entry& visited = table_[o_t];
  ++visited.k;
  ++visited.k_a[a_t];
  if (!visited.live) {
    visited.live = true;
    live_.push_back(o_t);
  }

  std::size_t keep = 0;
  for (std::size_t i = 0; i < live_.size(); ++i) {
    const std::uint32_t o = live_[i];
    Entry& e = o == o_t ? visited : table_.find(o)->second;
    bool any = false;
    if (o == o_t) {  // chi = 1
      const double w = 1.0 / static_cast<double>(e.k);
      e.beta = (1.0 - w) * g * e.beta + w;     // (1.25)
      e.v = (1.0 - w) * e.v + e.beta * delta;  // (1.26)
    } else {                                   // chi = 0
      e.beta *= g;
      e.v += e.beta * delta;
    }
    // Relative to the visit count: beta is about 1/K right after a visit, so a fixed threshold
    // would drop the trace of every observation visited more than 1/threshold times at once.
    if (e.beta * static_cast<double>(e.k) < p_.trace_threshold) {
      e.beta = 0;
    } else {
      any = true;
    }
    for (std::size_t a = 0; a < static_cast<std::size_t>(kActionCount); ++a) {
      const bool hit = o == o_t && a == a_t;
      if (!hit && e.beta_a[a] == 0) continue;
      if (hit) {
        const double w = 1.0 / static_cast<double>(e.k_a[a]);
        e.beta_a[a] = (1.0 - w) * g * e.beta_a[a] + w;      // (1.27)
        e.q[a] = (1.0 - w) * e.q[a] + e.beta_a[a] * delta;  // (1.28)
      } else {
        e.beta_a[a] *= g;
        e.q[a] += e.beta_a[a] * delta;
      }
      if (e.beta_a[a] * static_cast<double>(e.k_a[a]) < p_.trace_threshold) {
        e.beta_a[a] = 0;
      } else {
        any = true;
      }
    }
    if (any) {
      live_[keep++] = o;
    } else {
      e.live = false;
    }
  }
  live_.resize(keep);

  // (1.29)-(1.30) at the visited observation: move pi towards the greedy action.
  int best = -1;
  for (int a = 0; a < kActionCount; ++a) {
    if (visited.k_a[static_cast<std::size_t>(a)] == 0) continue;
    if (best < 0 ||
        visited.q[static_cast<std::size_t>(a)] > visited.q[static_cast<std::size_t>(best)])
      best = a;
  }
  // argmax of Q - V equals argmax of Q: V(o) does not depend on a.
  const auto eps = static_cast<float>(p_.epsilon);
  for (int a = 0; a < kActionCount; ++a) {
    float& p = visited.pi[static_cast<std::size_t>(a)];
    p = (1.0f - eps) * p + (a == best ? eps : 0.0f);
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
