#pragma once
// The Traffic interface over SUMO, in-process through libsumo. libsumo holds one simulation per
// process, so at most one SumoTraffic exists at a time.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "traffic/sumo_scenario.hpp"
#include "traffic/traffic.hpp"

namespace ecosim {

// The request (scenario, SUMO's --seed, which fully commanded runs do not depend on, the farthest a
// vehicle drives in one episode for route_laps, lane-change steps) and what the scenario must have.
struct SumoOptions : TrafficRequest {
  SumoScenario scenario{};  // lanes and vehicle types the scenario must have
};

// SUMO on the request's scenario (a TrafficFactory).
std::unique_ptr<Traffic> make_sumo_traffic(const TrafficRequest& request);

// The libsumo calls a SumoTraffic made outside its resets, for the benchmark's attribution.
struct SumoCallCounts {
  long long steps = 0, getters = 0, lane_reads = 0, lateral_reads = 0, set_speed = 0,
            change_lane = 0, collision_reports = 0;
  SumoCallCounts operator-(const SumoCallCounts& o) const {
    return {steps - o.steps,
            getters - o.getters,
            lane_reads - o.lane_reads,
            lateral_reads - o.lateral_reads,
            set_speed - o.set_speed,
            change_lane - o.change_lane,
            collision_reports - o.collision_reports};
  }
};

class SumoTraffic final : public Traffic {
 public:
  // Starts SUMO and checks the scenario: one closed ring of `lanes` lanes, the two vehicle types.
  // Throws InputError for a bad scenario, Error if SUMO cannot start.
  explicit SumoTraffic(const SumoOptions& options);
  ~SumoTraffic() override;
  SumoTraffic(const SumoTraffic&) = delete;

  static std::string version();  // e.g. "SUMO 1.15.0"

  const RingRoad& road() const override { return road_; }
  double vehicle_length_m() const override { return length_; }
  double vehicle_width_m() const override { return width_; }
  int lane_change_steps() const override { return options_.lane_change_steps; }
  void reset(const std::vector<Placement>& vehicles) override;
  VehicleState state(int vehicle) override;
  // The same values as state(i), with no libsumo getter for a vehicle at most steps: the position
  // computed as SUMO's ballistic update moves it, and read (with the lane) only where it can
  // differ; the speed the one last commanded (sumo_traffic.cpp).
  void read_states(const std::vector<char>& active, std::vector<VehicleState>& out) override;
  // On: read_states also reads every computed position and throws Error if SUMO's differs in any
  // bit (for tests; the arithmetic is SUMO's, so it never should).
  void check_computed_positions(bool on) { check_positions_ = on; }
  VehiclePose pose(int vehicle) override;
  void command(int vehicle, double speed, int lane) override;
  void step() override;
  void remove(int vehicle) override;
  std::vector<std::pair<int, int>> reported_collisions() override;

  const SumoCallCounts& calls() const { return calls_; }

  const std::string& vehicle_id(int vehicle) const {
    return ids_[static_cast<std::size_t>(vehicle)];
  }

 private:
  std::size_t edge_index(const std::string& edge) const;
  double lateral_offset(int vehicle);  // of a car changing lane, else 0
  int index_of(const std::string& id) const;

  SumoOptions options_;
  RingRoad road_;
  double length_ = 0;
  double width_ = 0;
  std::vector<std::string> routes_;  // per edge: a route starting there and going round
  std::vector<std::string> ids_;
  std::vector<int> last_lane_;
  std::vector<double> last_speed_;  // the speed last sent with setSpeed
  // Per vehicle: a lane change was commanded or is under way, so that its lateral offset must be
  // read (the others are at their lane's centre: reading only these keeps the step's cost).
  std::vector<char> changing_;
  std::vector<double> last_lateral_;  // the offset at the last read
  // Per vehicle: the lane it was last read on, that lane's ring offset, length and index, and the
  // position on it and the speed at the last read, with the step it was made after (read_states).
  struct LaneSeen {
    std::string lane_id;
    double edge_offset_m = 0;
    double lane_length_m = 0;
    int index = 0;
    double lane_pos_m = 0;
    double speed_mps = 0;
    long long after_step = -1;
  };
  std::vector<LaneSeen> lane_seen_;
  long long steps_ = 0;  // Simulation::step calls outside resets
  bool check_positions_ = false;
  SumoCallCounts calls_;
};

}  // namespace ecosim
