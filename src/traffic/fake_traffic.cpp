#include "traffic/fake_traffic.hpp"

#include <cmath>
#include <numbers>

#include "util/errors.hpp"

namespace ecosim {

RingRoad make_test_ring(double circumference_m, int lanes) {
  RingRoad r;
  r.circumference_m = circumference_m;
  r.lanes = lanes;
  r.edges = {"ring"};
  r.edge_offset_m = {0.0};
  r.edge_length_m = {circumference_m};
  return r;
}

FakeTraffic::FakeTraffic(RingRoad road, double vehicle_length_m, int lane_change_steps,
                         double vehicle_width_m, double dt_s)
    : road_(std::move(road)),
      length_(vehicle_length_m),
      lane_change_steps_(lane_change_steps),
      width_(vehicle_width_m),
      dt_(dt_s) {}

FakeTraffic::Car& FakeTraffic::car(int vehicle) {
  if (vehicle < 0 || vehicle >= static_cast<int>(cars_.size()) || !cars_[vehicle].present) {
    throw Error("fake traffic: vehicle " + std::to_string(vehicle) + " is not known");
  }
  return cars_[static_cast<std::size_t>(vehicle)];
}

void FakeTraffic::reset(const std::vector<Placement>& vehicles) {
  cars_.clear();
  for (const auto& p : vehicles) {
    cars_.push_back(
        {{wrap_ring(p.s, road_.circumference_m), p.lane, p.speed, 0.0}, p.speed, p.lane, true});
  }
}

VehicleState FakeTraffic::state(int vehicle) { return car(vehicle).now; }

VehiclePose FakeTraffic::pose(int vehicle) {
  // Draw the ring as a circle, lane 0 outermost, so that poses are distinct and finite.
  const Car& c = car(vehicle);
  const double radius = road_.circumference_m / (2 * std::numbers::pi) +
                        road_.lane_width_m * (road_.lanes - 1 - c.now.lane) - c.now.lateral_m;
  const double phi = c.now.s / road_.circumference_m * 2 * std::numbers::pi;
  return {radius * std::cos(phi), radius * std::sin(phi), 90.0 - phi * 180.0 / std::numbers::pi,
          road_.edges[0]};
}

void FakeTraffic::command(int vehicle, double speed, int lane) {
  Car& c = car(vehicle);
  c.cmd_speed = speed;
  c.cmd_lane = lane;
}

void FakeTraffic::step() {
  for (Car& c : cars_) {
    if (!c.present) continue;
    c.now.s = wrap_ring(c.now.s + 0.5 * (c.now.speed + c.cmd_speed) * dt_, road_.circumference_m);
    c.now.speed = c.cmd_speed;
    const int from = c.now.lane;
    if (c.cmd_lane == from) {
      c.now.lateral_m = 0;  // a change under way ends at its target's centre
    } else if (changing_lane(c.now) || lane_change_steps_ == 1) {
      c.now.lateral_m = 0;  // taken back to its origin from the line, or a change of one step
    } else {
      // The first half of a change of 2 steps: on the line, with the target's index.
      c.now.lateral_m = (c.cmd_lane > from ? -0.5 : 0.5) * road_.lane_width_m;
    }
    c.now.lane = c.cmd_lane;
  }
}

void FakeTraffic::remove(int vehicle) { car(vehicle).present = false; }

bool FakeTraffic::present(int vehicle) const {
  return vehicle >= 0 && vehicle < static_cast<int>(cars_.size()) &&
         cars_[static_cast<std::size_t>(vehicle)].present;
}

}  // namespace ecosim
