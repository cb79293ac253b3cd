#pragma once
// An episode of the ego and one level-1 car on the fake traffic, each driving a given policy: the
// staging of the problem-scenario and safety add-on tests.
#include <string>

#include "episode/episode_loop.hpp"

namespace ecosim::test {

// The ego drives `ego`; car 1 is a level-1 car driving `car`.
struct TwoCars {
  std::string ego, car;
  int ego_lane;
  double ego_s, ego_speed;
  int car_lane;
  double car_s, car_speed;
};

// Episodes of 3 steps, horizon 100 m, lane changes of `lane_change_s` (2: the default world, or 1).
Plan two_car_plan(const TwoCars& c, int lane_change_s = 2, EgoAddon addon = EgoAddon::None);
EpisodeResult run_two_cars(const TwoCars& c, const Plan& plan, Driver& ego);
// With the plan's own ego driver (make_ego_driver).
EpisodeResult run_two_cars(const TwoCars& c, int lane_change_s = 2,
                           EgoAddon addon = EgoAddon::None);

}  // namespace ecosim::test
