// The ego as an agent stepped from outside (issue 22's environment): driven by a policy that draws
// from the environment's stream, its episodes are `ecosim run`'s, step for step.
#include "episode/ego_env.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "config/vehicle_file.hpp"
#include "experiment/policy_factory.hpp"
#include "support/ring_states.hpp"
#include "util/data_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

struct Collect final : EpisodeSink {
  std::vector<EpisodeResult> episodes;
  bool wants_steps() const override { return true; }
  void on_episode(const EpisodeResult& r) override { episodes.push_back(r); }
};

Plan av_plan() {
  static const VehicleFile v = load_vehicle_file(default_vehicle_path());
  Plan p;
  p.vehicle = v.params;
  p.config.seed = 42;
  p.config.cars_min = 15;
  p.config.cars_max = 25;
  p.config.episode_steps = 80;
  p.config.record_steps = RecordSteps::All;
  // The shipped AV w/ e drives the ego; random level-1 cars make lane changes and collisions.
  p.ego_policy = make_policy((data_dir().parent_path() / "policies/av_with_e.policy").string(), 0,
                             "ego.policy");
  p.config.mix = {0.5, 0.5, 0};
  p.level_policy = {make_policy("level0", 11, "l0"), make_policy("random", 11, "l1"),
                    make_policy("level0", 11, "l2")};
  return p;
}

void expect_same_episode(const EpisodeResult& a, const EpisodeResult& b, int k) {
  EXPECT_EQ(a.steps, b.steps) << k;
  EXPECT_EQ(a.ego_collision_step, b.ego_collision_step) << k;
  EXPECT_EQ(a.reward_sum.total, b.reward_sum.total) << k;
  EXPECT_EQ(a.energy_j, b.energy_j) << k;
  EXPECT_EQ(a.distance_m, b.distance_m) << k;
  EXPECT_EQ(a.soc_end_pct, b.soc_end_pct) << k;
  EXPECT_EQ(a.collisions, b.collisions) << k;
  EXPECT_EQ(a.lane_changes_total, b.lane_changes_total) << k;
  EXPECT_EQ(a.vehicle_steps.size(), b.vehicle_steps.size()) << k;
  ASSERT_EQ(a.ego_steps.size(), b.ego_steps.size()) << k;
  for (std::size_t i = 0; i < a.ego_steps.size(); ++i) {
    const EgoStepRow &x = a.ego_steps[i], &y = b.ego_steps[i];
    EXPECT_EQ(x.action, y.action) << k << " " << i;
    EXPECT_EQ(x.speed_mps, y.speed_mps) << k << " " << i;
    EXPECT_EQ(x.observation, y.observation) << k << " " << i;
    EXPECT_EQ(x.source, y.source) << k << " " << i;
    EXPECT_EQ(x.reward.total, y.reward.total) << k << " " << i;
    // NaN-safe: the probability is recorded the same way.
    EXPECT_EQ(std::isnan(x.probability), std::isnan(y.probability)) << k << " " << i;
    if (!std::isnan(x.probability)) {
      EXPECT_EQ(x.probability, y.probability) << k << " " << i;
    }
  }
}

// The ego's policy drawing from env.rng() drives, step for step, the episodes run_episodes gives
// with the plan's ego driver.
void expect_env_drives_the_episodes_of_run(const Plan& plan) {
  FakeTraffic run_traffic{test::ring3(), test::kCar}, env_traffic{test::ring3(), test::kCar};
  Collect run;
  const auto driver = make_ego_driver(plan);
  const std::vector<int> episodes{0, 1, 2, 3, 4, 5, 6, 7};
  run_episodes(run_traffic, plan, *driver, episodes, run);

  EgoEnv env(env_traffic, plan);
  int collided = 0, changes = 0;
  for (int k : episodes) {
    env.reset(k);
    double rewards = 0;
    while (env.running()) {
      const PolicyChoice c =
          plan.ego_policy->choose(env.observation(), env.action_mask(), env.rng());
      const EgoStepResult s = env.step(c.action, c.probability, c.source);
      EXPECT_EQ(s.carried_out, c.action);  // the policy draws only what is carried out
      rewards += s.reward.total;
      EXPECT_EQ(env.running(), !s.terminated && !s.truncated);
    }
    const EpisodeResult r = env.finish();
    EXPECT_DOUBLE_EQ(rewards, r.reward_sum.total);
    expect_same_episode(run.episodes.at(static_cast<std::size_t>(k)), r, k);
    collided += r.ego_collision_step ? 1 : 0;
    changes += r.ego_lane_changes;
  }
  // The comparison covers lane changes of the ego (and, if any, its collisions).
  EXPECT_GT(changes, 0);
  ::testing::Test::RecordProperty("ego_collisions", collided);
}

TEST(EgoEnv, APolicyDrawingFromTheEnvironmentsStreamDrivesTheEpisodesOfRun) {
  expect_env_drives_the_episodes_of_run(av_plan());
}

// With a stream per vehicle (eval's cells), env.rng() is the ego's own stream: drawing from the
// episode's instead would give other episodes.
TEST(EgoEnv, WithAStreamPerVehicleThePolicyDrawsFromTheEgosStream) {
  Plan plan = av_plan();
  plan.vehicle_streams = true;
  expect_env_drives_the_episodes_of_run(plan);
}

TEST(EgoEnv, AnActionThatIsNotAllowedIsCarriedOutAsMaintain) {
  const Plan plan = av_plan();
  FakeTraffic traffic{test::ring3(), test::kCar};
  EgoEnv env(traffic, plan);
  bool tried = false;
  for (int k = 0; k < 20 && !tried; ++k) {
    env.reset(k);
    const ActionMask mask = env.action_mask();
    for (int a = 0; a < kActionCount && !tried; ++a) {
      if (mask.allowed(static_cast<Action>(a))) continue;
      EXPECT_EQ(env.step(static_cast<Action>(a)).carried_out, Action::Maintain);
      EXPECT_EQ(env.episode().ego_steps.back().action, static_cast<int>(Action::Maintain));
      tried = true;
    }
  }
  EXPECT_TRUE(tried) << "no start with a forbidden action in 20 episodes: the test proves nothing";
}

TEST(EgoEnv, StepWithoutAnEpisodeIsRefused) {
  const Plan plan = av_plan();
  FakeTraffic traffic{test::ring3(), test::kCar};
  EgoEnv env(traffic, plan);
  EXPECT_THROW(env.step(Action::Maintain), Error);
  env.reset(0);
  while (env.running()) env.step(Action::Maintain);
  EXPECT_THROW(env.step(Action::Maintain), Error);
  const EpisodeResult r = env.finish();
  EXPECT_GT(r.steps, 0);
  EXPECT_LE(r.steps, 80);
  EXPECT_THROW(env.finish(), Error);
  EXPECT_THROW(env.reset(-1), InputError);
  EXPECT_THROW(EgoEnv(traffic, plan, 12), InputError);
}

}  // namespace
}  // namespace ecosim
