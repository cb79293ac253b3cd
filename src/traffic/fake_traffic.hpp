#pragma once
// In-memory traffic for unit tests: exact ballistic kinematics (s += (v_old + v_new) / 2 dt),
// lane changes as SUMO makes them (measured): in 1 step they land within it; in 2 the car's lane
// index is the target after the first, its centre on the lane line, and it is centred after the
// second; taken back from the line, it is at its origin's centre after the step. No collision
// reports. Tests set states directly.
#include "traffic/traffic.hpp"

namespace ecosim {

class FakeTraffic final : public Traffic {
 public:
  FakeTraffic(RingRoad road, double vehicle_length_m, int lane_change_steps = 2,
              double vehicle_width_m = 2.0, double dt_s = 1.0);

  const RingRoad& road() const override { return road_; }
  double vehicle_length_m() const override { return length_; }
  double vehicle_width_m() const override { return width_; }
  int lane_change_steps() const override { return lane_change_steps_; }
  void reset(const std::vector<Placement>& vehicles) override;
  VehicleState state(int vehicle) override;
  VehiclePose pose(int vehicle) override;
  void command(int vehicle, double speed, int lane) override;
  void step() override;
  void remove(int vehicle) override;
  std::vector<std::pair<int, int>> reported_collisions() override { return reported_; }

  // Test hooks. The reported pairs are returned after every step, across resets.
  void set_reported_collisions(std::vector<std::pair<int, int>> r) { reported_ = std::move(r); }
  bool present(int vehicle) const;

 private:
  struct Car {
    VehicleState now;
    double cmd_speed;
    int cmd_lane;
    bool present;
  };
  Car& car(int vehicle);
  RingRoad road_;
  double length_;
  int lane_change_steps_;
  double width_;
  double dt_;
  std::vector<Car> cars_;
  std::vector<std::pair<int, int>> reported_;
};

// A ring of `lanes` lanes and the given circumference made of one edge, for tests.
RingRoad make_test_ring(double circumference_m, int lanes);

}  // namespace ecosim
