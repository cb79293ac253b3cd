#include "recorded_calls.hpp"

namespace ecosim::bench {
namespace {

TrafficCall call(TrafficCall::Kind kind, int vehicle = 0, double speed = 0, int lane = 0) {
  TrafficCall c;
  c.kind = kind;
  c.vehicle = vehicle;
  c.speed = speed;
  c.lane = lane;
  return c;
}

}  // namespace

void RecordingTraffic::reset(const std::vector<Placement>& vehicles) {
  TrafficCall& c = calls_.emplace_back();
  c.kind = TrafficCall::Reset;
  c.placements = vehicles;
  sumo_.reset(vehicles);
}

VehicleState RecordingTraffic::state(int vehicle) {
  calls_.push_back(call(TrafficCall::State, vehicle));
  return sumo_.state(vehicle);
}

void RecordingTraffic::read_states(const std::vector<char>& active,
                                   std::vector<VehicleState>& out) {
  TrafficCall& c = calls_.emplace_back();
  c.kind = TrafficCall::ReadStates;
  c.active = active;
  sumo_.read_states(active, out);
}

VehiclePose RecordingTraffic::pose(int vehicle) {
  calls_.push_back(call(TrafficCall::Pose, vehicle));
  return sumo_.pose(vehicle);
}

void RecordingTraffic::command(int vehicle, double speed, int lane) {
  calls_.push_back(call(TrafficCall::Command, vehicle, speed, lane));
  sumo_.command(vehicle, speed, lane);
}

void RecordingTraffic::step() {
  calls_.push_back(call(TrafficCall::Step));
  sumo_.step();
}

void RecordingTraffic::remove(int vehicle) {
  calls_.push_back(call(TrafficCall::Remove, vehicle));
  sumo_.remove(vehicle);
}

std::vector<std::pair<int, int>> RecordingTraffic::reported_collisions() {
  calls_.push_back(call(TrafficCall::Collisions));
  return sumo_.reported_collisions();
}

long long replay_calls(SumoTraffic& sumo, const std::vector<TrafficCall>& calls) {
  long long steps = 0;
  std::vector<VehicleState> states;
  for (const TrafficCall& c : calls) {
    switch (c.kind) {
      case TrafficCall::Reset:
        sumo.reset(c.placements);
        break;
      case TrafficCall::State:
        sumo.state(c.vehicle);
        break;
      case TrafficCall::ReadStates:
        sumo.read_states(c.active, states);
        break;
      case TrafficCall::Pose:
        sumo.pose(c.vehicle);
        break;
      case TrafficCall::Command:
        sumo.command(c.vehicle, c.speed, c.lane);
        break;
      case TrafficCall::Step:
        sumo.step();
        ++steps;
        break;
      case TrafficCall::Remove:
        sumo.remove(c.vehicle);
        break;
      case TrafficCall::Collisions:
        sumo.reported_collisions();
        break;
    }
  }
  return steps;
}

}  // namespace ecosim::bench
