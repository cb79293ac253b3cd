#pragma once
// The narrow interface between the controller and whatever moves the vehicles: SUMO through
// libsumo for runs (src/sumo), an in-memory fake for unit tests (fake_traffic.hpp). Vehicles are
// addressed by their index in the placement list of the current episode.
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
  int lane = 0;
  double speed = 0;
};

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
  // Speed for the coming step and the lane to be in at its end (the current lane or a neighbour).
  virtual void command(int vehicle, double speed, int lane) = 0;
  virtual void step() = 0;
  virtual void remove(int vehicle) = 0;
  // Pairs (collider, victim) that the simulator itself reported in the last step.
  virtual std::vector<std::pair<int, int>> reported_collisions() = 0;
};

}  // namespace ecosim
