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

TEST(UniformRandomPolicy, DrawsTheSevenAndCarriesOutAMaskedOneAsMaintain) {
  Rng rng(7);
  ActionMask m = ActionMask::all();
  m.forbid(Action::MoveLeft);
  m.forbid(Action::HardAccelerate);
  const UniformRandomPolicy p;
  std::map<Action, int> seen;
  for (int i = 0; i < 7000; ++i) ++seen[p.act(Observation{}, m, rng)];
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(seen.count(Action::MoveLeft), 0u);
  EXPECT_EQ(seen.count(Action::HardAccelerate), 0u);
  // Maintain: its own seventh and the two masked sevenths.
  EXPECT_NEAR(seen[Action::Maintain], 3000, 200);
  for (const auto& [a, n] : seen) {
    if (a != Action::Maintain) {
      EXPECT_NEAR(n, 1000, 150) << action_name(a);
    }
  }
  for (int i = 0; i < 50; ++i) {
    const PolicyChoice c = p.choose(Observation{}, m, rng);
    EXPECT_DOUBLE_EQ(c.probability, c.action == Action::Maintain ? 3.0 / 7 : 1.0 / 7);
  }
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

// The defect of issue 18: with the preferred action masked, the leftovers were renormalised and
// a third action was drawn on their strength. Under the rule the masked mass is Maintain's.
TEST(TabularPolicy, AMaskedPreferredActionIsCarriedOutAsMaintainNeverAsALeftover) {
  TabularPolicy p("t", kLevelKObservations, std::make_shared<Level0Policy>());
  const Observation o = front(RangeCat::Far, RateCat::Stable);
  // Prefers decelerate (0.98); the leftovers are 0.01 maintain, 0.01 move left.
  p.set_row(o.index(), {0.01f, 0.f, 0.98f, 0.f, 0.f, 0.01f, 0.f});
  ActionMask m = ActionMask::all();
  m.forbid(Action::Decelerate);  // at the speed floor
  Rng rng(3);
  int maintain = 0, left = 0;
  for (int i = 0; i < 20000; ++i) {
    const Action a = p.act(o, m, rng);
    ASSERT_TRUE(a == Action::Maintain || a == Action::MoveLeft) << action_name(a);
    (a == Action::Maintain ? maintain : left)++;
  }
  // Renormalised, move left would have been half the draws (10,000); here it keeps its 1 %.
  EXPECT_NEAR(left, 200, 60);
  EXPECT_NEAR(maintain, 19800, 60);
}

TEST(TabularPolicy, RecordsTheProbabilityOfWhatWasCarriedOut) {
  TabularPolicy p("t", kLevelKObservations, std::make_shared<Level0Policy>());
  const Observation o = front(RangeCat::Far, RateCat::Stable);
  p.set_row(o.index(), {0.5f, 0.25f, 0.f, 0.f, 0.f, 0.25f, 0.f});
  ActionMask m = ActionMask::all();
  m.forbid(Action::MoveLeft);
  Rng rng(3);
  int maintain = 0, accelerate = 0;
  for (int i = 0; i < 8000; ++i) {
    const PolicyChoice c = p.choose(o, m, rng);
    EXPECT_EQ(c.source, PolicySource::Kept);
    if (c.action == Action::Maintain) {
      EXPECT_DOUBLE_EQ(c.probability, 0.75);  // 0.5 of its own, 0.25 of the masked move left
      ++maintain;
    } else {
      ASSERT_EQ(c.action, Action::Accelerate);
      EXPECT_DOUBLE_EQ(c.probability, 0.25);
      ++accelerate;
    }
  }
  EXPECT_NEAR(maintain, 6000, 250);
  EXPECT_NEAR(accelerate, 2000, 250);
  EXPECT_DOUBLE_EQ(carried_out_probability(p.row(o.index())->data(), m, Action::MoveLeft), 0.0);
}

TEST(CarriedOut, DrawsOneUniformAndIgnoresTheMaskForTheDraw) {
  // The same stream with and without a mask draws the same actions; the mask only decides
  // which of them are carried out.
  const float row[kActionCount] = {0.1f, 0.2f, 0.1f, 0.1f, 0.2f, 0.2f, 0.1f};
  ActionMask m = ActionMask::all();
  m.forbid(Action::HardDecelerate);
  m.forbid(Action::MoveRight);
  Rng a(11), b(11);
  for (int i = 0; i < 2000; ++i) {
    const Action free = sample_carried_out(row, ActionMask::all(), a);
    EXPECT_EQ(sample_carried_out(row, m, b), carried_out(free, m));
  }
  EXPECT_EQ(a.next(), b.next());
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
