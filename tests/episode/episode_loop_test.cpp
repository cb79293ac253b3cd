// The episode loop on the in-memory fake traffic.
#include "episode/episode_loop.hpp"

#include <gtest/gtest.h>

#include <map>

#include "config/vehicle_file.hpp"
#include "experiment/policy_factory.hpp"
#include "support/hand_episode.hpp"
#include "support/ring_states.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

using test::hand_spec;
using test::leaf;

// Keeps what the loop reports.
struct Collect final : EpisodeSink {
  bool steps = true;
  std::vector<EgoDecision> decisions;
  std::vector<EpisodeResult> episodes;
  bool wants_steps() const override { return steps; }
  void on_ego_decision(const EgoDecision& d) override { decisions.push_back(d); }
  void on_episode(const EpisodeResult& r) override { episodes.push_back(r); }
};

struct Rig {
  Plan plan;
  FakeTraffic traffic{test::ring3(), test::kCar};
  Rig(const std::string& ego = "level0", const std::string& l1 = "level0") {
    plan.vehicle = leaf();
    if (ego == "fsm") {
      plan.ego = EgoKind::Fsm;
    } else {
      plan.ego_policy = make_policy(ego, 0, "ego");
    }
    plan.level_policy = {make_policy("level0", 11, "l0"), make_policy(l1, 11, "l1"),
                         make_policy("level0", 11, "l2")};
  }
  ExperimentConfig& config() { return plan.config; }
  EpisodeResult run(const EpisodeSpec& spec, Collect* sink = nullptr) {
    return run_on(traffic, spec, sink);
  }
  EpisodeResult run_on(Traffic& t, const EpisodeSpec& spec, Collect* sink = nullptr) {
    Collect own;
    const auto driver = make_ego_driver(plan);
    EpisodeLoop loop(t, plan, *driver);
    Rng rng(11);
    return loop.run(spec, rng, sink != nullptr ? *sink : own);
  }
  EpisodeResult run_drawn(int k) {
    Collect sink;
    const auto driver = make_ego_driver(plan);
    run_episodes(traffic, plan, *driver, {k}, sink);
    return sink.episodes.at(0);
  }
};

TEST(EpisodeLoop, LevelZeroTrafficNeverChangesLaneOrSpeedsUp) {
  Rig rig;
  rig.config().cars_min = rig.config().cars_max = 30;
  for (int k = 0; k < 5; ++k) {
    const auto r = rig.run_drawn(k);
    EXPECT_EQ(r.lane_changes_total, 0);
    std::map<int, std::pair<double, int>> last;  // vehicle -> (speed, lane)
    for (const auto& row : r.vehicle_steps) {
      const auto it = last.find(row.vehicle);
      if (it != last.end()) {
        EXPECT_LE(row.speed, it->second.first + 1e-12)
            << "vehicle " << row.vehicle << " step " << row.step;
        EXPECT_EQ(row.lane, it->second.second);
      }
      last[row.vehicle] = {row.speed, row.lane};
    }
  }
}

TEST(EpisodeLoop, RecordsEveryVehicleAtEveryStepAndTheEgoPowertrain) {
  Rig rig;
  rig.config().cars_min = rig.config().cars_max = 10;
  rig.config().episode_steps = 50;
  const auto r = rig.run_drawn(0);
  ASSERT_EQ(r.steps, 50);
  EXPECT_EQ(r.vehicle_steps.size(), 11u * 51u);
  ASSERT_EQ(r.ego_steps.size(), 50u);
  double distance = 0, reward = 0;
  for (const auto& e : r.ego_steps) {
    distance = e.powertrain.distance_m;
    reward += e.reward.total;
  }
  EXPECT_DOUBLE_EQ(distance, r.distance_m);
  EXPECT_NEAR(reward, r.reward_sum.total, 1e-9);
  EXPECT_GT(r.energy_j, 0);
  EXPECT_LT(r.soc_end_pct, 60.0 + 40.0);
  EXPECT_NEAR(r.mean_speed_mps, r.distance_m / 50.0, 1e-12);
  EXPECT_EQ(r.diagnostics.steps, 50);
}

// The world before the traction limit (kinematics.powertrain_limit none): the command is followed.
TEST(EpisodeLoop, WithoutTheLimitEgoSpeedFollowsTheCommandAndStopsAtTheBound) {
  Rig rig("constant:hard_accelerate");
  rig.config().episode_steps = 5;
  rig.config().kinematics.powertrain_limit = PowertrainLimit::None;
  const auto r = rig.run(hand_spec({{true, 1, 0, 20.0}}, {kEgoLevel}));
  std::vector<double> speeds;
  for (const auto& e : r.ego_steps) speeds.push_back(e.speed_mps);
  EXPECT_EQ(speeds, (std::vector<double>{25.0, 27.22, 27.22, 27.22, 27.22}));
  // At the bound hard acceleration is masked: the ego maintains (action 0).
  EXPECT_EQ(r.ego_steps[1].action, static_cast<int>(Action::HardAccelerate));
  EXPECT_EQ(r.ego_steps[2].action, static_cast<int>(Action::Maintain));
  // Ballistic distance: (20 + 25) / 2 + (25 + 27.22) / 2 + 3 * 27.22.
  EXPECT_NEAR(r.distance_m, 22.5 + 26.11 + 3 * 27.22, 1e-9);
}

// With the traction limit (the default) the ego reaches what its motor gives, is charged for
// that, and its step rows say what it was told and what it did; the battery never makes energy.
// Without the limit, the same command is followed and the balance breaks.
TEST(EpisodeLoop, TheEgoReachesWhatItsMotorGivesAndIsChargedForThat) {
  Rig rig("constant:hard_accelerate");
  rig.config().episode_steps = 8;
  const auto r = rig.run(hand_spec({{true, 1, 0, 20.0}}, {kEgoLevel}));
  const TractionLimit limit(leaf());
  LimitCounts expected;
  double v = 20.0;
  ASSERT_EQ(r.ego_steps.size(), 8u);
  for (const auto& e : r.ego_steps) {
    const double wanted = std::min(v + 5.0, 27.22);
    const double reached = limit.limit(v, wanted, 1.0, expected);
    EXPECT_EQ(e.commanded_mps, wanted) << e.step;
    EXPECT_EQ(e.speed_mps, reached) << e.step;
    EXPECT_LT(reached - v, 3.0) << e.step;  // never +5 m/s at highway speed
    EXPECT_EQ(e.powertrain.accel_mps2, reached - v) << e.step;
    // The action recorded is the one drawn, hard accelerate while allowed.
    if (v < 27.22) {
      EXPECT_EQ(e.action, static_cast<int>(Action::HardAccelerate)) << e.step;
    }
    v = reached;
  }
  EXPECT_GE(expected.steps, 3);
  EXPECT_EQ(r.ego_limit.steps, expected.steps);
  EXPECT_DOUBLE_EQ(r.ego_limit.cut_mps, expected.cut_mps);
  EXPECT_EQ(r.diagnostics.motor_torque_saturated, 0);
  EXPECT_EQ(r.ego_balance_violations, 0);
  // The reward's speed term is the speed reached: v = (V - v_n) / a_n with V the reached speed.
  EXPECT_NEAR(r.ego_steps[0].reward.v, (r.ego_steps[0].speed_mps - 22.22) / 2.5, 1e-12);

  rig.config().kinematics.powertrain_limit = PowertrainLimit::None;
  const auto old = rig.run(hand_spec({{true, 1, 0, 20.0}}, {kEgoLevel}));
  EXPECT_EQ(old.ego_steps[0].speed_mps, 25.0);
  EXPECT_EQ(old.ego_limit.steps, 0);
  EXPECT_GT(old.diagnostics.motor_torque_saturated, 0);
  EXPECT_GT(old.ego_balance_violations, 0);
}

// The cars are limited too, each on its level's vehicle (powertrain_limit all), and not with ego.
TEST(EpisodeLoop, TheCarsReachWhatTheirMotorGivesUnlessOnlyTheEgoIsLimited) {
  const auto car_speeds = [](PowertrainLimit who) {
    Rig rig("level0", "constant:hard_accelerate");
    rig.config().episode_steps = 4;
    rig.config().kinematics.powertrain_limit = who;
    const auto r =
        rig.run(hand_spec({{true, 0, 400, 20.0}, {false, 1, 100, 18.0}}, {kEgoLevel, 1}));
    std::vector<double> v;
    for (const auto& row : r.vehicle_steps) {
      if (row.vehicle == 1) v.push_back(row.speed);
    }
    return std::pair{v, r.cars_limit};
  };
  const auto [limited, cut] = car_speeds(PowertrainLimit::All);
  const TractionLimit limit(leaf());
  LimitCounts n;
  double v = 18.0;
  ASSERT_EQ(limited.size(), 5u);
  for (std::size_t k = 1; k < limited.size(); ++k) {
    v = limit.limit(v, std::min(v + 5.0, 27.22), 1.0, n);
    EXPECT_EQ(limited[k], v) << k;
  }
  EXPECT_EQ(cut.steps, n.steps);
  const auto [unlimited, no_cut] = car_speeds(PowertrainLimit::Ego);
  EXPECT_EQ(unlimited[1], 23.0);
  EXPECT_EQ(no_cut.steps, 0);
}

// The loop one decision at a time (what an environment stepped from outside uses) is the same
// episode as run(): begin, step until false, finish; current() grows by one step per step.
TEST(EpisodeLoop, SteppedOneDecisionAtATimeItIsTheSameEpisodeAsRun) {
  Rig rig("random", "random");
  rig.config().cars_min = rig.config().cars_max = 20;
  rig.config().episode_steps = 60;
  for (int k = 0; k < 3; ++k) {
    Rng draw = Rng::for_stream(5, static_cast<std::uint64_t>(k));
    const EpisodeSpec spec =
        draw_episode(rig.config(), rig.traffic.road(), rig.traffic.vehicle_length_m(), k, draw);
    Rng a = draw, b = draw;
    Collect whole, stepped;
    const auto ego_a = make_ego_driver(rig.plan);
    const EpisodeResult ra = EpisodeLoop(rig.traffic, rig.plan, *ego_a).run(spec, a, whole);
    const auto ego_b = make_ego_driver(rig.plan);
    EpisodeLoop loop(rig.traffic, rig.plan, *ego_b);
    loop.begin(spec, b, stepped);
    int steps = 0;
    bool more = true;
    while (more) {
      more = loop.step();
      EXPECT_EQ(loop.current().steps, ++steps);
    }
    EXPECT_FALSE(loop.step());  // over: nothing more happens
    EXPECT_EQ(loop.current().steps, steps);
    const EpisodeResult rb = loop.finish();
    EXPECT_EQ(rb.steps, ra.steps);
    EXPECT_EQ(rb.reward_sum.total, ra.reward_sum.total);
    EXPECT_EQ(rb.energy_j, ra.energy_j);
    EXPECT_EQ(rb.ego_collision_step, ra.ego_collision_step);
    EXPECT_EQ(rb.lane_changes_total, ra.lane_changes_total);
    ASSERT_EQ(rb.ego_steps.size(), ra.ego_steps.size());
    for (std::size_t i = 0; i < ra.ego_steps.size(); ++i) {
      EXPECT_EQ(rb.ego_steps[i].action, ra.ego_steps[i].action) << i;
      EXPECT_EQ(rb.ego_steps[i].speed_mps, ra.ego_steps[i].speed_mps) << i;
    }
    EXPECT_EQ(stepped.decisions.size(), whole.decisions.size());
    ASSERT_EQ(stepped.episodes.size(), 1u);
    EXPECT_EQ(a.next(), b.next());  // the stream left where run() left it
  }
}

TEST(EpisodeLoop, EgoCollisionEndsTheEpisode) {
  Rig rig("constant:hard_accelerate");
  // The ego at 25 m/s, 20 m behind a level-0 car at the lower bound that cannot slow further.
  const auto r = rig.run(hand_spec({{true, 1, 100, 25.0}, {false, 1, 126, 17.22}}, {kEgoLevel, 0}));
  ASSERT_TRUE(r.ego_collision_step.has_value());
  EXPECT_EQ(r.steps, *r.ego_collision_step);
  EXPECT_LT(r.steps, 200);
  EXPECT_EQ(*r.ego_collision_kind, CollisionKind::RearEnd);
  EXPECT_EQ(r.reward_sum.c, -1.0);
  ASSERT_EQ(r.collision_rows.size(), 1u);
  EXPECT_EQ(r.collision_rows[0].a, 0);
}

TEST(EpisodeLoop, OtherCollidingCarsAreRemovedAndTheEpisodeGoesOn) {
  Rig rig("level0", "constant:hard_accelerate");
  rig.config().episode_steps = 30;
  const auto r = rig.run(hand_spec({{true, 0, 400, 20.0},
                                    {false, 1, 100, 25.0},    // level 1: hard accelerates
                                    {false, 1, 126, 17.22}},  // level 0 at the lower bound
                                   {kEgoLevel, 1, 0}));
  EXPECT_FALSE(r.ego_collision_step.has_value());
  EXPECT_EQ(r.steps, 30);
  ASSERT_EQ(r.collision_rows.size(), 1u);
  EXPECT_EQ(r.collision_rows[0].kind, CollisionKind::RearEnd);
  EXPECT_FALSE(rig.traffic.present(1));
  EXPECT_FALSE(rig.traffic.present(2));
  EXPECT_TRUE(rig.traffic.present(0));
  // Only the ego is recorded after the collision step.
  const int after = r.collision_rows[0].step + 1;
  for (const auto& row : r.vehicle_steps) {
    if (row.step >= after) {
      EXPECT_EQ(row.vehicle, 0);
    }
  }
}

TEST(EpisodeLoop, APairOnlySumoReportsIsCountedOncePerEpisode) {
  Rig rig;
  rig.config().episode_steps = 20;
  // SUMO (here the fake) keeps reporting cars 1 and 2, 200 m apart, at every step.
  rig.traffic.set_reported_collisions({{2, 1}});
  const auto r = rig.run(hand_spec(
      {{true, 0, 0, 20.0}, {false, 1, 100, 20.0}, {false, 1, 300, 20.0}}, {kEgoLevel, 0, 0}));
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.sumo_only_collisions, 1);
  EXPECT_TRUE(r.collision_rows.empty());
}

TEST(EpisodeLoop, LaneChangesAreCountedForTheEgo) {
  Rig rig("constant:move_left");
  rig.config().episode_steps = 6;
  const auto r = rig.run(hand_spec({{true, 0, 0, 20.0}}, {kEgoLevel}));
  // 0 -> 1 over steps 1-2, 1 -> 2 over 3-4, then the left lane masks the move. Mid-change the
  // move is masked too (the change is committed): carried out as maintain, at no effort.
  EXPECT_EQ(r.ego_lane_changes, 2);
  const std::vector<int> effort = {-3, 0, -3, 0, 0, 0};
  ASSERT_EQ(r.ego_steps.size(), effort.size());
  for (std::size_t k = 0; k < effort.size(); ++k) {
    EXPECT_EQ(r.ego_steps[k].reward.u, effort[k]) << "step " << k + 1;
  }
  std::vector<int> lanes;
  for (const auto& row : r.vehicle_steps) {
    if (row.vehicle == 0 && row.step > 0) lanes.push_back(row.lane);
  }
  EXPECT_EQ(lanes, (std::vector<int>{1, 1, 2, 2, 2, 2}));
}

TEST(EpisodeLoop, OneStepLaneChangesRemainAvailable) {
  Rig rig("constant:move_left");
  rig.config().episode_steps = 4;
  rig.config().kinematics.lane_change_s = 1;
  FakeTraffic one_step(test::ring3(), test::kCar, 1);
  const auto r = rig.run_on(one_step, hand_spec({{true, 0, 0, 20.0}}, {kEgoLevel}));
  EXPECT_EQ(r.ego_lane_changes, 2);  // 0 -> 1 -> 2, then the left lane masks the move
  EXPECT_EQ(r.ego_steps[1].reward.u, -3);
  EXPECT_EQ(r.ego_steps[2].reward.u, 0);
  // A traffic whose changes take another number of steps than the plan's is refused.
  EXPECT_THROW(rig.run(hand_spec({{true, 0, 0, 20.0}}, {kEgoLevel})), Error);
}

TEST(EpisodeLoop, TheFsmIsADriverLikeAnyOtherAndItsModesAreCounted) {
  Rig rig("fsm");
  rig.config().episode_steps = 20;
  const auto r = rig.run(hand_spec({{true, 1, 0, 20.0}, {false, 1, 60, 20.0}}, {kEgoLevel, 0}));
  EXPECT_TRUE(r.fsm);
  int steps = 0;
  for (int m : r.fsm_mode_steps) steps += m;
  EXPECT_EQ(steps, r.steps);
  Rig policy_rig;
  EXPECT_FALSE(policy_rig.run(hand_spec({{true, 1, 0, 20.0}}, {kEgoLevel})).fsm);
}

TEST(EpisodeLoop, EveryEgoDecisionReachesTheSinkWithItsObservationAndReward) {
  Rig rig("random");
  rig.config().episode_steps = 12;
  Collect sink;
  const auto r =
      rig.run(hand_spec({{true, 1, 0, 20.0}, {false, 0, 30, 20.0}}, {kEgoLevel, 0}), &sink);
  ASSERT_EQ(sink.decisions.size(), static_cast<std::size_t>(r.steps));
  ASSERT_EQ(sink.episodes.size(), 1u);
  for (std::size_t t = 0; t < sink.decisions.size(); ++t) {
    EXPECT_GE(sink.decisions[t].observed, 0);
    EXPECT_LT(sink.decisions[t].observed, static_cast<std::int64_t>(kAvStates));
    EXPECT_EQ(static_cast<int>(sink.decisions[t].action), r.ego_steps[t].action);
  }
}

TEST(EpisodeLoop, StepsAreKeptOnlyIfASinkWantsThem) {
  Rig rig;
  Collect sink;
  sink.steps = false;
  const auto r = rig.run(hand_spec({{true, 1, 0, 20.0}}, {kEgoLevel}), &sink);
  EXPECT_TRUE(r.vehicle_steps.empty());
  EXPECT_TRUE(r.ego_steps.empty());
  Collect a, b;
  a.steps = false;
  SinkList both({&a, &b});
  EXPECT_TRUE(both.wants_steps());
}

TEST(EpisodeLoop, RunEpisodesStopsBeforeTheNextEpisodeWhenAsked) {
  Rig rig;
  rig.config().episode_steps = 3;
  Collect sink;
  std::atomic<bool> stop{true};
  const auto driver = make_ego_driver(rig.plan);
  run_episodes(rig.traffic, rig.plan, *driver, {0, 1, 2}, sink, &stop);
  EXPECT_TRUE(sink.episodes.empty());
  stop = false;
  run_episodes(rig.traffic, rig.plan, *driver, {2, 0}, sink, &stop);
  ASSERT_EQ(sink.episodes.size(), 2u);
  EXPECT_EQ(sink.episodes[0].spec.index, 2);
  // Episode k is the same whatever came before it.
  EXPECT_EQ(sink.episodes[1].reward_sum.total, rig.run_drawn(0).reward_sum.total);
}

}  // namespace
}  // namespace ecosim
