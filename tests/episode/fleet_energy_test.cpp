// The fleet's energy (issue 23) on the in-memory fake traffic: every car on its level's
// powertrain from its commanded speed, as `ecosim cycle` drives the powertrain through a cycle.
#include <gtest/gtest.h>

#include "config/vehicle_file.hpp"
#include "episode/episode_loop.hpp"
#include "powertrain/cycle_simulation.hpp"
#include "powertrain/drive_cycle.hpp"
#include "support/hand_episode.hpp"
#include "support/ring_states.hpp"
#include "util/data_dir.hpp"

namespace ecosim {
namespace {

using test::hand_spec;
using test::leaf;

// Commands speed[t] at decision t + 1 (the ego is asked first each step, and counts the steps
// for every driver sharing `step`), staying in its lane.
class TraceDriver final : public Driver {
 public:
  TraceDriver(std::vector<double> speed, int* step, bool counts)
      : speed_(std::move(speed)), step_(step), counts_(counts) {}
  void begin_episode() override {
    if (counts_) *step_ = 0;
  }
  DriverCommand decide(const DriverView& v, Rng&) override {
    if (counts_) ++*step_;
    const std::size_t t = std::min(static_cast<std::size_t>(*step_), speed_.size() - 1);
    return {speed_[t], v.self.lane, Action::Maintain};
  }

 private:
  std::vector<double> speed_;
  int* step_;
  bool counts_;
};

struct Collect final : EpisodeSink {
  std::vector<EpisodeResult> episodes;
  bool wants_steps() const override { return false; }
  void on_ego_decision(const EgoDecision&) override {}
  void on_episode(const EpisodeResult& r) override { episodes.push_back(r); }
};

Plan fleet_plan(int steps) {
  Plan p;
  p.vehicle = leaf();
  p.config.episode_steps = steps;
  p.config.record_steps = RecordSteps::None;
  BevParams heavy = leaf();  // level 2 on a heavier car, to see each level's own powertrain
  heavy.mass_kg *= 1.5;
  p.level_vehicle = std::array<BevParams, 3>{leaf(), leaf(), heavy};
  p.fleet_energy = true;
  return p;
}

TEST(FleetEnergy, CarsFollowingADriveCycleUseWhatEcosimCycleComputes) {
  const DriveCycle udds = read_drive_cycle(data_dir() / "cycles" / "udds.csv");
  const int steps = static_cast<int>(udds.speed_mps.size()) - 1;
  Plan plan = fleet_plan(steps);
  FakeTraffic traffic{test::ring3(), test::kCar};
  int step = 0;
  TraceDriver ego(udds.speed_mps, &step, true), cars(udds.speed_mps, &step, false);
  EpisodeLoop loop(traffic, plan, ego, {&cars, &cars, &cars});
  const double v0 = udds.speed_mps[0];
  // Everyone at the cycle's speed, apart: nobody closes in on anybody.
  const EpisodeSpec spec = hand_spec({{true, 0, 0, v0},
                                      {false, 1, 100, v0},
                                      {false, 2, 200, v0},
                                      {false, 0, 250, v0},
                                      {false, 1, 350, v0}},
                                     {kEgoLevel, 0, 1, 2, 2});
  Collect sink;
  Rng rng(1);
  const EpisodeResult r = loop.run(spec, rng, sink);
  ASSERT_EQ(r.steps, steps);
  ASSERT_FALSE(r.ego_collision_step);
  ASSERT_TRUE(r.fleet_counted);
  ASSERT_EQ(r.car_energy.size(), 4u);

  const CycleResult ego_cycle = simulate_cycle(leaf(), udds, 60);
  EXPECT_EQ(r.energy_j, ego_cycle.final_state.energy_j);  // the ego's own, as before
  const CycleResult car = simulate_cycle(leaf(), udds, kFleetSocPct);
  const CycleResult heavy = simulate_cycle((*plan.level_vehicle)[2], udds, kFleetSocPct);
  double fleet = r.energy_j;
  for (std::size_t i = 0; i < r.car_energy.size(); ++i) {
    const CarEnergy& c = r.car_energy[i];
    const CycleResult& expected = c.level == 2 ? heavy : car;
    EXPECT_EQ(c.energy_j, expected.final_state.energy_j) << "car " << i;
    EXPECT_EQ(c.distance_m, expected.final_state.distance_m) << "car " << i;
    EXPECT_FALSE(c.removed_step) << "car " << i;
    fleet += c.energy_j;
  }
  EXPECT_EQ(fleet, ego_cycle.final_state.energy_j + 2 * car.final_state.energy_j +
                       2 * heavy.final_state.energy_j);
  EXPECT_GT(heavy.final_state.energy_j, 1.05 * car.final_state.energy_j);  // its own powertrain
}

TEST(FleetEnergy, ACarRemovedAfterACollisionCountsUntilItsRemoval) {
  Plan plan = fleet_plan(10);
  FakeTraffic traffic{test::ring3(), test::kCar};
  int step = 0;
  // The level-1 car at 30 m/s runs into the level-0 car at 20 m/s 30 m ahead of its front bumper.
  TraceDriver ego(std::vector<double>(11, 22.0), &step, true);
  TraceDriver slow(std::vector<double>(11, 20.0), &step, false);
  TraceDriver fast(std::vector<double>(11, 30.0), &step, false);
  EpisodeLoop loop(traffic, plan, ego, {&slow, &fast, &slow});
  const EpisodeSpec spec =
      hand_spec({{true, 0, 0, 22}, {false, 2, 100 + test::kCar + 30, 20}, {false, 2, 100, 30}},
                {kEgoLevel, 0, 1});
  Collect sink;
  Rng rng(1);
  const EpisodeResult r = loop.run(spec, rng, sink);
  ASSERT_EQ(r.steps, 10);
  ASSERT_EQ(r.car_energy.size(), 2u);
  const CarEnergy &hit = r.car_energy[0], &hitter = r.car_energy[1];
  ASSERT_TRUE(hitter.removed_step);
  ASSERT_TRUE(hit.removed_step);
  const int k = *hitter.removed_step;
  EXPECT_EQ(*hit.removed_step, k);
  EXPECT_GE(k, 2);
  EXPECT_LT(k, 10);
  // Each counts the k steps it drove, at its own speed.
  DriveCycle c30{"c30", 1.0, {}, std::vector<double>(static_cast<std::size_t>(k) + 1, 30.0)};
  DriveCycle c20{"c20", 1.0, {}, std::vector<double>(static_cast<std::size_t>(k) + 1, 20.0)};
  EXPECT_EQ(hitter.energy_j, simulate_cycle(leaf(), c30, kFleetSocPct).final_state.energy_j);
  EXPECT_EQ(hit.energy_j, simulate_cycle(leaf(), c20, kFleetSocPct).final_state.energy_j);
  EXPECT_DOUBLE_EQ(hitter.distance_m, 30.0 * k);
}

TEST(FleetEnergy, APlanWithoutTheFleetCountsTheEgoOnly) {
  Plan plan = fleet_plan(5);
  plan.level_vehicle.reset();
  plan.fleet_energy = false;
  FakeTraffic traffic{test::ring3(), test::kCar};
  int step = 0;
  TraceDriver ego(std::vector<double>(6, 22.0), &step, true),
      cars(std::vector<double>(6, 22.0), &step, false);
  EpisodeLoop loop(traffic, plan, ego, {&cars, &cars, &cars});
  Collect sink;
  Rng rng(1);
  const EpisodeResult r =
      loop.run(hand_spec({{true, 0, 0, 22}, {false, 1, 100, 22}}, {kEgoLevel, 1}), rng, sink);
  EXPECT_FALSE(r.fleet_counted);
  EXPECT_TRUE(r.car_energy.empty());
  EXPECT_GT(r.energy_j, 0);
}

}  // namespace
}  // namespace ecosim
