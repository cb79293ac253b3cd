#pragma once
// The calls-only arm of cosim_step_bench (issue 31): what the episode loop asks of SUMO, recorded
// while it runs and then replayed on the same SumoTraffic with none of ecosim's logic. The replay
// makes exactly the libsumo calls the loop's steps made (the same reads, the lateral positions of
// the cars changing lane, the same commands, removals and collision reports), so that
//   (c) ecosim  -  (g) the calls alone  =  ecosim's own work per step, and
//   (g)  -  (a) bare libsumo            =  the price of those calls.
#include <vector>

#include "sumo/sumo_traffic.hpp"

namespace ecosim::bench {

struct TrafficCall {
  enum Kind { Reset, State, ReadStates, Pose, Command, Step, Remove, Collisions } kind;
  int vehicle = 0;
  double speed = 0;
  int lane = 0;
  std::vector<char> active;           // ReadStates
  std::vector<Placement> placements;  // Reset
};

// A Traffic that forwards to `sumo` and appends every call to `calls`.
class RecordingTraffic final : public Traffic {
 public:
  RecordingTraffic(SumoTraffic& sumo, std::vector<TrafficCall>& calls)
      : sumo_(sumo), calls_(calls) {}
  const RingRoad& road() const override { return sumo_.road(); }
  double vehicle_length_m() const override { return sumo_.vehicle_length_m(); }
  double vehicle_width_m() const override { return sumo_.vehicle_width_m(); }
  int lane_change_steps() const override { return sumo_.lane_change_steps(); }
  void reset(const std::vector<Placement>& vehicles) override;
  VehicleState state(int vehicle) override;
  void read_states(const std::vector<char>& active, std::vector<VehicleState>& out) override;
  VehiclePose pose(int vehicle) override;
  void command(int vehicle, double speed, int lane) override;
  void step() override;
  void remove(int vehicle) override;
  std::vector<std::pair<int, int>> reported_collisions() override;

 private:
  SumoTraffic& sumo_;
  std::vector<TrafficCall>& calls_;
};

// Makes the recorded calls again on `sumo`; returns the decision steps among them.
long long replay_calls(SumoTraffic& sumo, const std::vector<TrafficCall>& calls);

}  // namespace ecosim::bench
