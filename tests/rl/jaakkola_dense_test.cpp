// The learner's lazy updates against a dense implementation of the definitions on a small
// observation space: every observation and pair updated every step, the Rbar correction applied to
// every entry at every step (V = S - M Rbar_t), the policy step applied to every observation of
// the space each step when asked. Both see the same random episodes, rewards with rare collision
// penalties, and traces cut at the same threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rl/jaakkola_learner.hpp"
#include "util/rng.hpp"

namespace ecosim {
namespace {

constexpr int kObs = 5;
constexpr std::size_t kA = kActionCount;

// The definitions, over all of O x A every step.
struct Dense {
  JaakkolaParams p;
  std::vector<double> v, beta, m;
  std::vector<std::uint64_t> k;
  std::vector<std::array<double, kA>> q, beta_a, m_a;
  std::vector<std::array<std::uint64_t, kA>> k_a;
  std::vector<std::array<double, kA>> pi;
  std::uint64_t t = 0;
  double reward_sum = 0, rbar = 0;

  explicit Dense(JaakkolaParams params)
      : p(params),
        v(kObs),
        beta(kObs),
        m(kObs),
        k(kObs),
        q(kObs),
        beta_a(kObs),
        m_a(kObs),
        k_a(kObs),
        pi(kObs) {
    for (auto& row : pi) row.fill(1.0 / kA);
  }
  double gamma() const {
    const double tau = p.gamma_tau_steps;
    return 1.0 - (1.0 - p.gamma0) * tau / (tau + static_cast<double>(t));
  }
  void begin_episode() {
    std::fill(beta.begin(), beta.end(), 0.0);
    for (auto& b : beta_a) b.fill(0);
  }
  int greedy(int o) const {
    int best = -1;
    for (std::size_t a = 0; a < kA; ++a) {
      if (p.greedy_set == GreedySet::Tried && k_a[o][a] == 0) continue;
      if (best < 0 || q[o][a] - v[o] > q[o][static_cast<std::size_t>(best)] - v[o])
        best = static_cast<int>(a);
    }
    return best;
  }
  void step_policy(int o) {
    const int g = greedy(o);
    if (g < 0) return;
    for (std::size_t a = 0; a < kA; ++a) {
      pi[o][a] = (1 - p.epsilon) * pi[o][a] + (static_cast<int>(a) == g ? p.epsilon : 0.0);
    }
  }
  void update(int o_t, int a_t, double r) {
    ++t;
    reward_sum += r;
    const double previous = rbar;
    rbar = reward_sum / static_cast<double>(t);
    const double g = gamma();
    ++k[o_t];
    ++k_a[o_t][a_t];
    for (int o = 0; o < kObs; ++o) {
      if (p.rbar_correction) {  // V and Q refer to Rbar_t: S - M Rbar_t
        v[o] -= m[o] * (rbar - previous);
        for (std::size_t a = 0; a < kA; ++a) q[o][a] -= m_a[o][a] * (rbar - previous);
      }
      const double w = o == o_t ? 1.0 / static_cast<double>(k[o]) : 0.0;
      beta[o] = (1 - w) * g * beta[o] + w;
      v[o] = (1 - w) * v[o] + beta[o] * (r - rbar);
      m[o] = (1 - w) * m[o] + beta[o];
      if (beta[o] * static_cast<double>(k[o]) < p.trace_threshold) beta[o] = 0;
      for (std::size_t a = 0; a < kA; ++a) {
        const double wa =
            o == o_t && static_cast<int>(a) == a_t ? 1.0 / static_cast<double>(k_a[o][a]) : 0.0;
        beta_a[o][a] = (1 - wa) * g * beta_a[o][a] + wa;
        q[o][a] = (1 - wa) * q[o][a] + beta_a[o][a] * (r - rbar);
        m_a[o][a] = (1 - wa) * m_a[o][a] + beta_a[o][a];
        if (beta_a[o][a] * static_cast<double>(k_a[o][a]) < p.trace_threshold) beta_a[o][a] = 0;
      }
    }
    if (p.policy_step == PolicyStep::Visited) {
      step_policy(o_t);
    } else {
      for (int o = 0; o < kObs; ++o) step_policy(o);
    }
  }
};

struct Agreement {
  double value = 0, policy = 0;  // the largest differences seen
};

// Runs both on the same random stream of episodes; returns the largest differences of V and Q
// (relative to their scale) and of pi over all steps and entries.
Agreement compare(JaakkolaParams p, int steps, std::uint64_t seed,
                  const JaakkolaParams* dense_params = nullptr) {
  JaakkolaLearner lazy(p);
  Dense dense(dense_params != nullptr ? *dense_params : p);
  Rng rng(seed);
  Agreement worst;
  int left = 0;
  for (int s = 0; s < steps; ++s) {
    if (left == 0) {  // a new episode of 1..30 steps
      left = 1 + static_cast<int>(rng.below(30));
      lazy.begin_episode();
      dense.begin_episode();
    }
    --left;
    // A skewed visit pattern: some observations are rare, so their traces die between visits.
    const int o = static_cast<int>(rng.below(rng.uniform() < 0.7 ? 2 : kObs));
    const int a = static_cast<int>(rng.below(rng.uniform() < 0.5 ? 2 : kA));
    const double r = rng.uniform() < 0.02 ? -1000.0 : rng.uniform(-5, 1);
    lazy.update(static_cast<std::uint32_t>(o), static_cast<Action>(a), r);
    dense.update(o, a, r);
    for (int x = 0; x < kObs; ++x) {
      const auto ux = static_cast<std::uint32_t>(x);
      const double scale = 1 + std::abs(dense.v[x]);
      worst.value = std::max(worst.value, std::abs(lazy.value(ux) - dense.v[x]) / scale);
      for (std::size_t b = 0; b < kA; ++b) {
        const double qs = 1 + std::abs(dense.q[x][b]);
        worst.value =
            std::max(worst.value,
                     std::abs(lazy.action_value(ux, static_cast<Action>(b)) - dense.q[x][b]) / qs);
      }
      const auto pi = lazy.policy(ux);
      for (std::size_t b = 0; b < kA; ++b) {
        worst.policy = std::max(worst.policy, std::abs(pi[b] - dense.pi[x][b]));
      }
    }
  }
  return worst;
}

JaakkolaParams params(bool correction, PolicyStep step, GreedySet greedy, double threshold) {
  JaakkolaParams p;
  p.epsilon = 0.05;
  p.gamma0 = 0.8;
  p.gamma_tau_steps = 500;  // gamma_t moves during the run
  p.trace_threshold = threshold;
  p.rbar_correction = correction;
  p.policy_step = step;
  p.greedy_set = greedy;
  return p;
}

TEST(JaakkolaDense, TheLazyRbarCorrectionIsTheDenseOneToRoundOff) {
  for (double threshold : {0.0, 1e-3, 0.05}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Agreement a =
          compare(params(true, PolicyStep::Visited, GreedySet::Tried, threshold), 5000, seed);
      EXPECT_LT(a.value, 1e-9) << "threshold " << threshold << " seed " << seed;
      EXPECT_LT(a.policy, 1e-5) << "threshold " << threshold << " seed " << seed;
    }
  }
}

TEST(JaakkolaDense, WithoutTheCorrectionValuesAreTheUncorrectedDefinition) {
  const Agreement a = compare(params(false, PolicyStep::Visited, GreedySet::Tried, 1e-3), 5000, 4);
  EXPECT_LT(a.value, 1e-9);
  EXPECT_LT(a.policy, 1e-5);
}

TEST(JaakkolaDense, TheLazyPolicyStepAtEveryObservationIsTheDenseOne) {
  // Exact without the correction: an untouched entry's values, so its greedy action, are fixed.
  for (GreedySet g : {GreedySet::Tried, GreedySet::All}) {
    for (std::uint64_t seed : {5u, 6u}) {
      const Agreement a = compare(params(false, PolicyStep::All, g, 1e-3), 5000, seed);
      EXPECT_LT(a.value, 1e-9);
      EXPECT_LT(a.policy, 1e-4) << "greedy set " << static_cast<int>(g) << " seed " << seed;
    }
  }
}

TEST(JaakkolaDense, WithTheCorrectionEveryObservationsStepUsesTheGreedyActionOfItsLastTouch) {
  // Values stay exact; pi may differ from the dense definition (which re-evaluates the greedy
  // action of every observation at every Rbar) by what this records (docs/training.md).
  const Agreement a = compare(params(true, PolicyStep::All, GreedySet::Tried, 1e-3), 5000, 8);
  EXPECT_LT(a.value, 1e-9);
  RecordProperty("largest_pi_difference", std::to_string(a.policy));
  std::printf("lazy all-observation step with the Rbar correction: largest |pi - dense| %.3g\n",
              a.policy);
}

TEST(JaakkolaDense, TheComparisonTellsTheSettingsApart) {
  // The same checks fail when the two sides differ in a setting: they are not vacuous.
  const JaakkolaParams on = params(true, PolicyStep::Visited, GreedySet::Tried, 1e-3);
  const JaakkolaParams off = params(false, PolicyStep::Visited, GreedySet::Tried, 1e-3);
  EXPECT_GT(compare(off, 5000, 7, &on).value, 1e-3);
  const JaakkolaParams all = params(false, PolicyStep::All, GreedySet::Tried, 1e-3);
  EXPECT_GT(compare(off, 5000, 7, &all).policy, 1e-2);
}

TEST(JaakkolaDense, ADeadEntryAccumulatesTheCorrectionOfEveryRbarChange) {
  // One visit to o = 3, then many steps elsewhere: V(3) must follow -M(3) (Rbar_t - Rbar_1).
  JaakkolaParams p = params(true, PolicyStep::Visited, GreedySet::Tried, 0.5);
  JaakkolaLearner l(p);
  l.begin_episode();
  l.update(3, Action::Maintain, -10);
  l.begin_episode();  // o = 3's trace is dead from here on
  const double v1 = l.value(3), m = l.table().at(3).m, r1 = l.average_reward();
  for (int s = 0; s < 200; ++s) l.update(0, Action::Maintain, 1.0);
  EXPECT_NEAR(l.value(3), v1 - m * (l.average_reward() - r1), 1e-12);
  EXPECT_GT(m, 0);
  // Untouched entries are not rewritten: the stored V is still the one of the last touch.
  EXPECT_EQ(l.table().at(3).v, v1);
}

}  // namespace
}  // namespace ecosim
