// Integration tests on real SUMO (libsumo in-process): kinematics under our commands, lane
// changes, the four collision kinds against SUMO's own report, and scenario checks.
#include "sumo/sumo_traffic.hpp"

#include <algorithm>
#include <random>

#include "driving/collisions.hpp"
#include "support/error_matchers.hpp"
#include "support/scenario_builder.hpp"
#include "traffic/fake_traffic.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

SumoOptions shipped() { return {{test::shipped_scenario(), 1}}; }
// Lane changes within the step (kinematics.lane_change_s: 1), as before issue 18.
SumoOptions one_step_changes() {
  SumoOptions o = shipped();
  o.lane_change_steps = 1;
  return o;
}

TEST(SumoTraffic, OpensTheShippedRing) {
  SumoTraffic t(shipped());
  EXPECT_DOUBLE_EQ(t.road().circumference_m, 2100.0);  // calibrated (docs/world.md)
  EXPECT_EQ(t.road().lanes, 3);
  EXPECT_EQ(t.road().edges.size(), 4u);
  EXPECT_DOUBLE_EQ(t.vehicle_length_m(), 6.0);
  EXPECT_THAT(SumoTraffic::version(), HasSubstr("1.15"));
}

TEST(SumoTraffic, InsertsWhereAndAsFastAsAsked) {
  SumoTraffic t(shipped());
  t.reset({{true, 2, 10.0, 22.0}, {false, 0, 600.0, 18.5}, {false, 1, 2099.0, 25.0}});
  const auto a = t.state(0), b = t.state(1), c = t.state(2);
  EXPECT_NEAR(a.s, 10.0, 1e-9);
  EXPECT_EQ(a.lane, 2);
  EXPECT_DOUBLE_EQ(a.speed, 22.0);
  EXPECT_NEAR(b.s, 600.0, 1e-9);
  EXPECT_NEAR(c.s, 2099.0, 1e-9);
  EXPECT_EQ(t.pose(1).edge, "e1");
}

TEST(SumoTraffic, SetSpeedReachesTheCommandedSpeedWithBallisticMotion) {
  SumoTraffic t(shipped());
  t.reset({{true, 1, 100.0, 20.0}});
  double s = 100.0, v = 20.0;
  for (double cmd : {22.5, 27.22, 17.22, 17.22, 19.72, 24.72}) {
    t.command(0, cmd, 1);
    t.step();
    const auto st = t.state(0);
    s = wrap_ring(s + 0.5 * (v + cmd), 2100.0);
    v = cmd;
    EXPECT_DOUBLE_EQ(st.speed, cmd);
    EXPECT_NEAR(st.s, s, 1e-6);
  }
}

TEST(SumoTraffic, LaneChangeLandsWithinTheStepAcrossEdges) {
  SumoTraffic t(one_step_changes());
  t.reset({{true, 0, 440.0, 20.0}});  // crosses from e0 to e1 during the next step
  t.command(0, 20.0, 1);
  t.step();
  EXPECT_EQ(t.state(0).lane, 1);
  t.command(0, 20.0, 2);
  t.step();
  EXPECT_EQ(t.state(0).lane, 2);
  t.command(0, 20.0, 2);
  t.step();
  EXPECT_EQ(t.state(0).lane, 2);               // stays
  EXPECT_THROW(t.command(0, 20.0, 3), Error);  // never sent to SUMO
}

// Changes of 2 s (the default): SUMO moves the car half a lane per step, exactly, and FakeTraffic
// makes the same states; taken back from the line, the car is at its origin's centre after the
// step and SUMO does not resume the change.
TEST(SumoTraffic, LaneChangeOfTwoStepsPassesTheLineAndCanBeTakenBack) {
  SumoTraffic t(shipped());
  FakeTraffic f(t.road(), t.vehicle_length_m());
  ASSERT_EQ(t.lane_change_steps(), 2);
  ASSERT_DOUBLE_EQ(t.road().lane_width_m, 3.6);
  ASSERT_DOUBLE_EQ(t.vehicle_width_m(), 2.0);
  const std::vector<Placement> p = {{true, 0, 110.0, 20.0}, {false, 2, 300.0, 22.0}};
  t.reset(p);
  f.reset(p);
  // Car 0: 0 -> 1 over two steps, then 1 -> 2 and taken back from the line. Car 1: 2 -> 1.
  const std::vector<std::pair<int, int>> lanes = {{1, 1}, {1, 1}, {2, 1}, {1, 1}, {1, 1}, {1, 1}};
  const std::vector<std::pair<int, double>> expect0 = {{1, -1.8}, {1, 0.0}, {2, -1.8},
                                                       {1, 0.0},  {1, 0.0}, {1, 0.0}};
  for (std::size_t k = 0; k < lanes.size(); ++k) {
    for (auto* traffic : {static_cast<Traffic*>(&t), static_cast<Traffic*>(&f)}) {
      traffic->command(0, 20.0, lanes[k].first);
      traffic->command(1, 22.0, lanes[k].second);
      traffic->step();
    }
    for (int v : {0, 1}) {
      const VehicleState a = t.state(v), b = f.state(v);
      EXPECT_EQ(a.lane, b.lane) << "step " << k + 1 << " vehicle " << v;
      EXPECT_DOUBLE_EQ(a.lateral_m, b.lateral_m) << "step " << k + 1 << " vehicle " << v;
      EXPECT_NEAR(a.s, b.s, 1e-6) << "step " << k + 1 << " vehicle " << v;
    }
    EXPECT_EQ(t.state(0).lane, expect0[k].first) << "step " << k + 1;
    EXPECT_DOUBLE_EQ(t.state(0).lateral_m, expect0[k].second) << "step " << k + 1;
  }
  std::vector<VehicleState> read;
  t.read_states({1, 1}, read);
  EXPECT_EQ(read[1].lane, 1);
  EXPECT_DOUBLE_EQ(read[1].lateral_m, 0.0);
}

// Runs one step of commands and returns our detection and SUMO's report.
struct StepOutcome {
  std::vector<Collision> ours;
  std::vector<std::pair<int, int>> sumo;
};
StepOutcome one_step(SumoTraffic& t, const std::vector<Placement>& p,
                     const std::vector<std::pair<double, int>>& commands) {
  t.reset(p);
  std::vector<VehicleState> before, after;
  for (std::size_t i = 0; i < p.size(); ++i) before.push_back(t.state(static_cast<int>(i)));
  for (std::size_t i = 0; i < p.size(); ++i) {
    t.command(static_cast<int>(i), commands[i].first, commands[i].second);
  }
  t.step();
  for (std::size_t i = 0; i < p.size(); ++i) after.push_back(t.state(static_cast<int>(i)));
  return {detect_collisions(before, after, std::vector<char>(p.size(), 1), t.road(),
                            t.vehicle_length_m(), t.vehicle_width_m()),
          t.reported_collisions()};
}

TEST(SumoTraffic, RearEndIsDetectedByBothUsAndSumo) {
  SumoTraffic t(one_step_changes());
  const auto o = one_step(t, {{true, 1, 100, 30}, {false, 1, 115, 10}}, {{30, 1}, {10, 1}});
  ASSERT_EQ(o.ours.size(), 1u);
  EXPECT_EQ(o.ours[0].kind, CollisionKind::RearEnd);
  EXPECT_FALSE(o.sumo.empty());
}

TEST(SumoTraffic, TwoCarsMergingIntoTheMiddleLaneAreDetectedByBoth) {
  SumoTraffic t(one_step_changes());
  const auto o = one_step(t, {{true, 0, 100, 20}, {false, 2, 103, 20}}, {{20, 1}, {20, 1}});
  ASSERT_EQ(o.ours.size(), 1u);
  EXPECT_EQ(o.ours[0].kind, CollisionKind::Merge);
  EXPECT_FALSE(o.sumo.empty());
}

TEST(SumoTraffic, LaneSwapIsDetectedByUsAndMissedBySumo) {
  SumoTraffic t(one_step_changes());
  const auto o = one_step(t, {{true, 0, 100, 20}, {false, 1, 100, 20}}, {{20, 1}, {20, 0}});
  ASSERT_EQ(o.ours.size(), 1u);
  EXPECT_EQ(o.ours[0].kind, CollisionKind::LaneSwap);
  EXPECT_TRUE(o.sumo.empty());  // the SUMO probe's finding; if SUMO learns it, update this
}

TEST(SumoTraffic, PassThroughIsDetectedByUsAndMissedBySumoWithBallisticSteps) {
  SumoTraffic t(one_step_changes());
  // F closes 30 m in one step and ends 10 m ahead of L without overlapping at either instant.
  const auto o = one_step(t, {{true, 2, 100, 30}, {false, 2, 120, 10}}, {{50, 2}, {10, 2}});
  ASSERT_EQ(o.ours.size(), 1u);
  EXPECT_EQ(o.ours[0].kind, CollisionKind::PassThrough);
  // Measured here: within one edge SUMO 1.15 reports this jump with --step-method.ballistic too;
  // on the 500 m ring, where the jump crossed an edge boundary, it reported none. Our geometric
  // rule is the source of truth.
  EXPECT_FALSE(o.sumo.empty());
}

TEST(SumoTraffic, TwoCarsMovingIntoTheMiddleOverTwoSecondsCollideInTheSecond) {
  SumoTraffic t(shipped());
  t.reset({{true, 0, 100, 20}, {false, 2, 103, 20}});
  std::vector<VehicleState> s0 = {t.state(0), t.state(1)}, s1, s2;
  const std::vector<char> active = {1, 1};
  for (int v : {0, 1}) t.command(v, 20, 1);
  t.step();
  t.read_states(active, s1);
  EXPECT_TRUE(detect_collisions(s0, s1, active, t.road(), t.vehicle_length_m(), t.vehicle_width_m())
                  .empty());  // on the two lines, 3.6 m apart
  EXPECT_TRUE(t.reported_collisions().empty());
  for (int v : {0, 1}) t.command(v, 20, 1);
  t.step();
  t.read_states(active, s2);
  const auto ours =
      detect_collisions(s1, s2, active, t.road(), t.vehicle_length_m(), t.vehicle_width_m());
  ASSERT_EQ(ours.size(), 1u);
  EXPECT_EQ(ours[0].kind, CollisionKind::Merge);
  EXPECT_FALSE(t.reported_collisions().empty());  // SUMO agrees, a step later than with 1 s
}

// read_states computes most positions instead of reading them (issue 31). With the check on, it
// also reads each computed one and throws if SUMO's differs in any bit; random traffic (speeds
// that jump and repeat, 2-s lane changes, some taken back from the line, cars crossing
// every edge end) must never make it throw, and every state must be what state(i) reads.
TEST(SumoTraffic, ComputedPositionsAreSumosToTheBit) {
  SumoTraffic t(shipped());
  t.check_computed_positions(true);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 31;
  const std::vector<double> steps = {0.0, 0.0, 0.0, 2.5, -2.5, 5.0, -5.0, 1.37, -0.61};
  for (int episode = 0; episode < 3; ++episode) {
    std::vector<Placement> p;
    for (int i = 0; i < n; ++i) {
      p.push_back({i == 0, i % 3, 2100.0 * i / n + 3.0 * u(rng), 15.0 + 15.0 * u(rng)});
    }
    t.reset(p);
    std::vector<double> speed(n);
    std::vector<int> target(n);
    for (int i = 0; i < n; ++i) speed[i] = p[i].speed, target[i] = p[i].lane;
    std::vector<VehicleState> read;
    for (int k = 0; k < 150; ++k) {
      ASSERT_NO_THROW(t.read_states(std::vector<char>(n, 1), read)) << "step " << k;
      for (int i = 0; i < n; ++i) {
        const VehicleState& s = read[static_cast<std::size_t>(i)];
        if (s.lateral_m == 0 && s.lane == target[i] && u(rng) < 0.05) {
          target[i] = s.lane == 0 ? 1 : s.lane == 2 ? 1 : s.lane + (u(rng) < 0.5 ? 1 : -1);
        } else if (s.lateral_m != 0 && u(rng) < 0.2) {
          target[i] = s.lane + (s.lateral_m > 0 ? 1 : -1);  // back to the lane it came from
        }
        const double dv = steps[static_cast<std::size_t>(u(rng) * steps.size())];
        speed[i] = std::clamp(speed[i] + dv, 5.0, 40.0);
        t.command(i, speed[i], target[i]);
      }
      t.step();
    }
    ASSERT_NO_THROW(t.read_states(std::vector<char>(n, 1), read));
    for (int i = 0; i < n; ++i) {
      const VehicleState direct = t.state(i);
      EXPECT_EQ(read[static_cast<std::size_t>(i)].s, direct.s) << "vehicle " << i;
      EXPECT_EQ(read[static_cast<std::size_t>(i)].lane, direct.lane) << "vehicle " << i;
    }
  }
}

// And it reads little: cars keeping their lane at steady speeds cost no getter at most steps.
TEST(SumoTraffic, CarsKeepingTheirLaneAreMostlyNotRead) {
  SumoTraffic t(shipped());
  const int n = 30;
  std::vector<Placement> p;
  for (int i = 0; i < n; ++i) p.push_back({i == 0, i % 3, 60.0 * i, 20.0 + 0.1 * i});
  t.reset(p);
  std::vector<VehicleState> read;
  t.read_states(std::vector<char>(n, 1), read);
  const long long before = t.calls().getters;
  for (int k = 0; k < 100; ++k) {
    for (int i = 0; i < n; ++i) t.command(i, 20.0 + 0.1 * i, i % 3);
    t.step();
    t.read_states(std::vector<char>(n, 1), read);
  }
  // Each car reaches an edge's end about once in 20 steps (4 reads: position and lane).
  EXPECT_LT(t.calls().getters - before, n * 100 / 4);
  EXPECT_GT(t.calls().getters - before, 0);
}

TEST(SumoTraffic, ATwoLaneRingIsRefusedWithWhatWasFound) {
  test::TempDir dir;
  const auto cfg = test::build_ring_scenario(dir, 2);
  EXPECT_THROW_MSG(
      SumoTraffic({cfg, 1}), InputError,
      HasSubstr("expected one closed ring of 3-lane edges, found edge 'e0' with 2 lanes"));
}

TEST(SumoTraffic, AStraightRoadIsRefused) {
  test::TempDir dir;
  const auto cfg = test::build_straight_scenario(dir);
  EXPECT_THROW_MSG(
      SumoTraffic({cfg, 1}), InputError,
      HasSubstr("expected one closed ring of 3-lane edges, found lane 'hw_0' leading to 0 lanes"));
}

TEST(SumoTraffic, AnotherThreeLaneRingWorks) {
  test::TempDir dir;
  const auto cfg = test::build_ring_scenario(dir, 3, 800);
  SumoTraffic t({cfg, 1});
  EXPECT_NEAR(t.road().circumference_m, 800.0, 1e-6);
}

TEST(SumoTraffic, MissingVehicleTypeIsRefused) {
  test::TempDir dir;
  const auto cfg = test::build_ring_scenario(dir, 3);
  dir.write("vehicles.rou.xml", "<routes><vType id=\"car\" length=\"6\"/></routes>\n");
  EXPECT_THROW_MSG(SumoTraffic({cfg, 1}), InputError, HasSubstr("expected a vehicle type 'ego'"));
}

TEST(SumoTraffic, MissingConfigurationIsAnInputError) {
  EXPECT_THROW_MSG(SumoTraffic({"/nonexistent/x.sumocfg", 1}), InputError,
                   HasSubstr("/nonexistent/x.sumocfg: no such SUMO configuration file"));
}

}  // namespace
}  // namespace ecosim
