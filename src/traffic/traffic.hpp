#pragma once
// The narrow interface between the controller and whatever moves the vehicles: SUMO through
// libsumo for runs (src/sumo), an in-memory fake for unit tests (fake_traffic.hpp). Vehicles are
// addressed by their index in the placement list of the current episode.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "traffic/ring_road.hpp"

namespace ecosim {

struct Placement {
  bool ego = false;
  int lane = 0;
  double s = 0;      // ring coordinate of the front bumper
  double speed = 0;  // m/s at the start of the episode
};

// What the controller reads of a vehicle each step.
struct VehicleState {
  double s = 0;  // ring coordinate of the front bumper
  int lane = 0;  // the simulator's lane index; a car changing lane has its target's from mid-way
  double speed = 0;
  // Offset of the vehicle's centre from the centre of `lane`, + to the left. Zero at a lane
  // centre. A lane change of 2 s (SUMO, measured) puts the centre on the lane line after its first
  // second, with `lane` already the target: lateral_m = -+ lane_width / 2, towards the origin.
  double lateral_m = 0;
};

// True while the vehicle is between two lane centres, i.e. in the middle of a lane change.
inline bool changing_lane(const VehicleState& v) { return v.lateral_m != 0; }
// The second lane the footprint overlaps while changing lane (the lane it came from), or -1. A
// 2-m footprint whose centre is on the line between two 3.6-m lanes overlaps both.
inline int other_lane(const VehicleState& v) {
  return v.lateral_m > 0 ? v.lane + 1 : v.lateral_m < 0 ? v.lane - 1 : -1;
}
// Whether the footprint overlaps `lane`.
inline bool overlaps_lane(const VehicleState& v, int lane) {
  return v.lane == lane || other_lane(v) == lane;
}
// The centre's lateral position across the road, from the centre of lane 0, + to the left.
inline double lateral_position_m(const VehicleState& v, double lane_width_m) {
  return v.lane * lane_width_m + v.lateral_m;
}

// Where a vehicle is drawn, for recording and replay.
struct VehiclePose {
  double x = 0, y = 0, angle = 0;
  std::string edge;
};

class Traffic {
 public:
  virtual ~Traffic() = default;
  virtual const RingRoad& road() const = 0;
  virtual double vehicle_length_m() const = 0;
  virtual double vehicle_width_m() const = 0;
  // Steps a lane change takes: 1 (it lands within the step) or 2 (world key
  // kinematics.lane_change_s; the car is on the lane line after the first).
  virtual int lane_change_steps() const = 0;

  // Removes every vehicle and starts an episode with these vehicles at these places and speeds.
  virtual void reset(const std::vector<Placement>& vehicles) = 0;
  virtual VehicleState state(int vehicle) = 0;
  // out[i] = state(i) for every vehicle with active[i]; the other entries of out are left as they
  // are (out is first resized to active.size() if smaller). One call a step, so that a simulator
  // can read all vehicles in the cheapest way it has.
  virtual void read_states(const std::vector<char>& active, std::vector<VehicleState>& out) {
    if (out.size() < active.size()) out.resize(active.size());
    for (std::size_t i = 0; i < active.size(); ++i) {
      if (active[i]) out[i] = state(static_cast<int>(i));
    }
  }
  virtual VehiclePose pose(int vehicle) = 0;
  // Speed for the coming step, and the lane the vehicle heads for. At a lane centre, a neighbour
  // of `lane` starts a lane change to it (lane_change_steps() steps). In the middle of a change,
  // its `lane` (the target) continues it, and the lane it came from takes it back there within
  // the step (an abort: the FSM's pause, issue 20's add-on).
  virtual void command(int vehicle, double speed, int lane) = 0;
  virtual void step() = 0;
  virtual void remove(int vehicle) = 0;
  // Pairs (collider, victim) that the simulator itself reported in the last step.
  virtual std::vector<std::pair<int, int>> reported_collisions() = 0;
};

// What a simulator needs to start for a run: the scenario, SUMO's seed, how far a vehicle drives
// in one episode and how many steps a lane change takes. The plan layer fills it from a plan
// (traffic_request in plan/plan.hpp); the factory that starts SUMO is in sumo/sumo_traffic.hpp,
// tests pass one that builds a FakeTraffic.
struct TrafficRequest {
  std::filesystem::path sumocfg;
  std::uint64_t seed = 0;
  double route_length_m = 0;
  int lane_change_steps = 2;
};

using TrafficFactory = std::function<std::unique_ptr<Traffic>(const TrafficRequest&)>;

}  // namespace ecosim
