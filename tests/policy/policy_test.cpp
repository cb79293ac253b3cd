#include "policy/policy.hpp"

#include <gtest/gtest.h>

#include <map>

#include "policy/level0_policy.hpp"
#include "policy/tabular_policy.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

Observation front(RangeCat r, RateCat q) {
  Observation o;
  o.values.fill(0);
  o.values[0] = static_cast<std::uint8_t>(r);
  o.values[1] = static_cast<std::uint8_t>(q);
  return o;
}

TEST(Level0Policy, RuleTable) {
  EXPECT_EQ(level0_action(front(RangeCat::Close, RateCat::Approaching)), Action::HardDecelerate);
  EXPECT_EQ(level0_action(front(RangeCat::Close, RateCat::Stable)), Action::Decelerate);
  EXPECT_EQ(level0_action(front(RangeCat::Nominal, RateCat::Approaching)), Action::Decelerate);
  EXPECT_EQ(level0_action(front(RangeCat::Close, RateCat::MovingAway)), Action::Maintain);
  EXPECT_EQ(level0_action(front(RangeCat::Nominal, RateCat::Stable)), Action::Maintain);
  EXPECT_EQ(level0_action(front(RangeCat::Far, RateCat::Approaching)), Action::Maintain);
}

TEST(Level0Policy, MaskedChoiceBecomesMaintain) {
  Rng rng(1);
  ActionMask m = ActionMask::all();
  m.forbid(Action::HardDecelerate);
  const Level0Policy p;
  EXPECT_EQ(p.act(front(RangeCat::Close, RateCat::Approaching), m, rng), Action::Maintain);
}

TEST(UniformRandomPolicy, DrawsEveryAllowedActionAndNoOther) {
  Rng rng(7);
  ActionMask m = ActionMask::all();
  m.forbid(Action::MoveLeft);
  m.forbid(Action::HardAccelerate);
  const UniformRandomPolicy p;
  std::map<Action, int> seen;
  for (int i = 0; i < 5000; ++i) ++seen[p.act(Observation{}, m, rng)];
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(seen.count(Action::MoveLeft), 0u);
  for (const auto& [a, n] : seen) EXPECT_NEAR(n, 1000, 150) << action_name(a);
}

TEST(ConstantPolicy, FallsBackToMaintainWhenMasked) {
  Rng rng(1);
  const ConstantPolicy p(Action::MoveLeft);
  EXPECT_EQ(p.act(Observation{}, ActionMask::all(), rng), Action::MoveLeft);
  ActionMask m = ActionMask::all();
  m.forbid(Action::MoveLeft);
  EXPECT_EQ(p.act(Observation{}, m, rng), Action::Maintain);
  EXPECT_EQ(p.name(), "constant:move_left");
}

TEST(TabularPolicy, SamplesItsRowRenormalisedOverTheMask) {
  TabularPolicy p("t", kLevelKObservations, std::make_shared<Level0Policy>());
  const Observation o = front(RangeCat::Far, RateCat::Stable);
  p.set_row(o.index(), {0.5f, 0.25f, 0.f, 0.f, 0.f, 0.25f, 0.f});
  ActionMask m = ActionMask::all();
  m.forbid(Action::MoveLeft);  // leaves 0.5 : 0.25, i.e. 2/3 : 1/3
  Rng rng(3);
  int maintain = 0, accelerate = 0;
  for (int i = 0; i < 9000; ++i) {
    const Action a = p.act(o, m, rng);
    ASSERT_TRUE(a == Action::Maintain || a == Action::Accelerate);
    (a == Action::Maintain ? maintain : accelerate)++;
  }
  EXPECT_NEAR(maintain, 6000, 250);
  EXPECT_NEAR(accelerate, 3000, 250);
}

TEST(TabularPolicy, UnvisitedStatesUseTheFallback) {
  TabularPolicy p("t", kLevelKObservations, std::make_shared<Level0Policy>());
  Rng rng(3);
  EXPECT_EQ(p.act(front(RangeCat::Close, RateCat::Approaching), ActionMask::all(), rng),
            Action::HardDecelerate);
  EXPECT_EQ(p.size(), 0u);
  EXPECT_THROW(p.set_row(0, {0, 0, 0, 0, 0, 0, 0}), Error);
}

TEST(Rng, StreamsAreReproducibleAndDistinct) {
  Rng a = Rng::for_stream(42, 7), b = Rng::for_stream(42, 7), c = Rng::for_stream(42, 8);
  const auto x = a.next();
  EXPECT_EQ(x, b.next());
  EXPECT_NE(x, c.next());
  Rng d(5);
  for (int i = 0; i < 1000; ++i) {
    const double u = d.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_LT(d.below(3), 3u);
  }
}

}  // namespace
}  // namespace ecosim
