#include "rl/jaakkola_learner.hpp"

#include <gtest/gtest.h>

#include "policy/policy.hpp"

namespace ecosim {
namespace {

// gamma_t = 0.5 for all practical purposes: tau is so large that 1 - gamma_t never moves.
JaakkolaParams half_gamma() {
  JaakkolaParams p;
  p.gamma0 = 0.5;
  p.gamma_tau_steps = 1e15;
  return p;
}

TEST(JaakkolaLearner, UpdatesMatchStepsWorkedOutByHand) {
  JaakkolaLearner l(half_gamma());
  l.begin_episode();
  // t = 1: o = 0, a = 1, R = 2. Rbar = 2, delta = 0. beta(0) = 1 (K = 1), V(0) = 0.
  l.update(0, Action::Accelerate, 2.0);
  const auto& e0 = l.table().at(0);
  EXPECT_DOUBLE_EQ(e0.beta, 1.0);
  EXPECT_DOUBLE_EQ(e0.v, 0.0);
  EXPECT_DOUBLE_EQ(e0.q[1], 0.0);
  // (1.29): pi(0, 1) = (1 - 0.01) / 7 + 0.01; the others (1 - 0.01) / 7.
  EXPECT_NEAR(e0.pi[1], 0.99 / 7 + 0.01, 1e-7);
  EXPECT_NEAR(e0.pi[0], 0.99 / 7, 1e-7);

  // t = 2: o = 1, a = 0, R = 4. Rbar = 3, delta = 1.
  //   o = 0 (not visited): beta = 0.5 * 1 = 0.5, V = 0 + 0.5 * 1 = 0.5; pair (0, 1) likewise Q =
  //   0.5. o = 1 (visited, K = 1): beta = 1, V = 0 * 0 + 1 * 1 = 1; pair (1, 0): Q = 1.
  l.update(1, Action::Maintain, 4.0);
  const auto& e1 = l.table().at(1);
  EXPECT_NEAR(e0.beta, 0.5, 1e-12);
  EXPECT_NEAR(e0.v, 0.5, 1e-12);
  EXPECT_NEAR(e0.q[1], 0.5, 1e-12);
  EXPECT_NEAR(e1.v, 1.0, 1e-12);
  EXPECT_NEAR(e1.q[0], 1.0, 1e-12);

  // t = 3: o = 0, a = 1, R = 0. Rbar = 2, delta = -2.
  //   o = 0 (visited, K = 2): beta = (1 - 1/2) 0.5 * 0.5 + 1/2 = 0.625,
  //                           V = (1 - 1/2) 0.5 + 0.625 * (-2) = -1.0; Q(0, 1) the same.
  //   o = 1: beta = 0.5, V = 1 + 0.5 * (-2) = 0; Q(1, 0) = 0.
  l.update(0, Action::Accelerate, 0.0);
  EXPECT_NEAR(e0.beta, 0.625, 1e-12);
  EXPECT_NEAR(e0.v, -1.0, 1e-12);
  EXPECT_NEAR(e0.q[1], -1.0, 1e-12);
  EXPECT_NEAR(e1.beta, 0.5, 1e-12);
  EXPECT_NEAR(e1.v, 0.0, 1e-12);
  EXPECT_NEAR(e1.q[0], 0.0, 1e-12);
  EXPECT_NEAR(l.average_reward(), 2.0, 1e-12);
  EXPECT_EQ(l.steps(), 3u);
}

TEST(JaakkolaLearner, TracesAreTruncatedAndResetSoLiveTracesStaySmall) {
  JaakkolaParams p = half_gamma();
  p.trace_threshold = 0.01;  // on beta K: observation 5 (K = 1) decays by 0.5 a step
  JaakkolaLearner l(p);
  l.begin_episode();
  l.update(5, Action::Maintain, 1.0);
  for (int i = 0; i < 10; ++i) l.update(6, Action::Maintain, 1.0);
  // 0.5^7 < 0.01: the trace of observation 5 has been dropped.
  EXPECT_EQ(l.live_traces(), 1u);
  EXPECT_EQ(l.table().at(5).beta, 0.0);
  l.begin_episode();
  EXPECT_EQ(l.live_traces(), 0u);
  EXPECT_EQ(l.table().at(6).beta, 0.0);
}

// An observation visited more than 1 / threshold times must still be credited with later rewards
// (review finding: a fixed threshold on beta, which is about 1/K, dropped such traces at once).
TEST(JaakkolaLearner, FrequentlyVisitedObservationsKeepTheirTraces) {
  for (int visits : {100, 20000, 50000}) {
    JaakkolaLearner l(half_gamma());
    for (int i = 0; i < visits; ++i) {
      if (i % 100 == 0) l.begin_episode();
      l.update(1, Action::Maintain, 0.0);
    }
    l.begin_episode();
    l.update(1, Action::Maintain, 0.0);
    const double q_before = l.table().at(1).q[0];
    l.update(2, Action::Maintain, -10000.0);  // a penalty one step after visiting o = 1
    const double change = l.table().at(1).q[0] - q_before;
    // beta(1, maintain) after the visit is about 1/K (the old trace was reset), times gamma 0.5.
    EXPECT_LT(change, -10000.0 * 0.4 / (visits + 1)) << visits << " visits";
  }
}

TEST(JaakkolaLearner, GammaRisesToOne) {
  JaakkolaLearner l;
  EXPECT_DOUBLE_EQ(l.gamma(0), 0.9);
  EXPECT_NEAR(l.gamma(1000000), 0.95, 1e-12);
  EXPECT_GT(l.gamma(1000000000), 0.9999);
}

// Runs a small problem: `step(state, action)` returns (reward, next state); the learner sees
// observe(state). Returns the mean reward of the last `tail` steps.
template <typename Step, typename Observe>
double run_problem(JaakkolaLearner& l, Step step, Observe observe, int steps, int tail, int seed) {
  Rng rng(static_cast<std::uint64_t>(seed));
  int state = 0;
  double tail_sum = 0;
  for (int t = 0; t < steps; ++t) {
    if (t % 200 == 0) l.begin_episode();
    const std::uint32_t o = observe(state);
    const Action a = sample_carried_out(l.policy(o).data(), ActionMask::all(), rng);
    const auto [r, next] = step(state, a);
    l.update(o, a, r);
    state = next;
    if (t >= steps - tail) tail_sum += r;
  }
  return tail_sum / tail;
}

// A two-state chain: in A, action 1 moves to B (reward 0); in B, action 0 earns 1 and returns to
// A. Every other action stays put for 0. The best memoryless policy (A -> 1, B -> 0) earns 0.5 a
// step; the reward of A's action comes one step late, so the traces must carry it back.
TEST(JaakkolaLearner, LearnsTheTwoStateChain) {
  JaakkolaLearner l;
  auto step = [](int s, Action a) -> std::pair<double, int> {
    if (s == 0) return {0.0, a == Action::Accelerate ? 1 : 0};
    return a == Action::Maintain ? std::pair{1.0, 0} : std::pair{0.0, 1};
  };
  const double tail = run_problem(
      l, step, [](int s) { return static_cast<std::uint32_t>(s); }, 60000, 5000, 1);
  EXPECT_GT(l.policy(0)[1], 0.8f);
  EXPECT_GT(l.policy(1)[0], 0.8f);
  EXPECT_GT(tail, 0.4);  // uniform random: about 1/14
}

// Two states that look the same (Singh, Jaakkola and Jordan's aliasing example). Action 0 in S1
// moves to S2 for +1 and in S2 stays for -1; action 1 in S2 moves to S1 for +1 and in S1 stays for
// -1; the other actions stay for -1. Each deterministic memoryless policy ends up earning -1 per
// step; choosing actions 0 and 1 half of the time each earns 0: the best policy is stochastic.
TEST(JaakkolaLearner, FindsTheStochasticPolicyOfAnAliasedPomdp) {
  JaakkolaLearner l;
  auto step = [](int s, Action a) -> std::pair<double, int> {
    if (a == Action::Maintain) return s == 0 ? std::pair{1.0, 1} : std::pair{-1.0, 1};
    if (a == Action::Accelerate) return s == 1 ? std::pair{1.0, 0} : std::pair{-1.0, 0};
    return {-1.0, s};
  };
  const double tail = run_problem(
      l, step, [](int) { return 0u; }, 60000, 10000, 2);
  const auto& pi = l.policy(0);
  EXPECT_GT(pi[0], 0.25f);
  EXPECT_GT(pi[1], 0.25f);
  EXPECT_GT(pi[0] + pi[1], 0.95f);
  EXPECT_GT(tail, -0.5);  // every deterministic policy: -1
}

}  // namespace
}  // namespace ecosim
