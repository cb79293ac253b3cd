#include "support/two_car_episode.hpp"

#include "config/vehicle_file.hpp"
#include "experiment/policy_factory.hpp"
#include "support/ring_states.hpp"

namespace ecosim::test {
namespace {

struct Discard final : EpisodeSink {
  bool wants_steps() const override { return false; }
  void on_episode(const EpisodeResult&) override {}
};

}  // namespace

Plan two_car_plan(const TwoCars& c, int lane_change_s, EgoAddon addon) {
  static const VehicleFile vehicle = load_vehicle_file(default_vehicle_path());
  Plan plan;
  plan.vehicle = vehicle.params;
  plan.config.episode_steps = 3;
  plan.config.observation.horizon_m = 100;
  plan.config.kinematics.lane_change_s = lane_change_s;
  plan.config.ego_addon = addon;
  plan.ego_policy = make_policy(c.ego, 0, "ego");
  plan.level_policy = {make_policy("level0", 11, "l0"), make_policy(c.car, 11, "l1"),
                       make_policy("level0", 11, "l2")};
  return plan;
}

EpisodeResult run_two_cars(const TwoCars& c, const Plan& plan, Driver& ego) {
  FakeTraffic traffic(ring3(), kCar, lane_change_steps(plan.config.kinematics));
  EpisodeSpec spec;
  spec.cars = 1;
  spec.soc_start_pct = 60;
  spec.levels = {kEgoLevel, 1};
  spec.placements = {{true, c.ego_lane, c.ego_s, c.ego_speed},
                     {false, c.car_lane, c.car_s, c.car_speed}};
  EpisodeLoop loop(traffic, plan, ego);
  Rng rng(3);
  Discard sink;
  return loop.run(spec, rng, sink);
}

EpisodeResult run_two_cars(const TwoCars& c, int lane_change_s, EgoAddon addon) {
  const Plan plan = two_car_plan(c, lane_change_s, addon);
  const auto ego = make_ego_driver(plan);
  return run_two_cars(c, plan, *ego);
}

}  // namespace ecosim::test
