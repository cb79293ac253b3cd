#include "sumo/sumo_traffic.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "traffic/network_description.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"
#include "util/number_text.hpp"

namespace ecosim {
namespace {

bool g_running = false;  // libsumo: one simulation per process

// The ring's lane width, the same for every lane (a car's lateral position is lane * width plus
// its offset, spec section 2).
double lane_width(const RingRoad& road, const std::string& source) {
  double width = 0;
  for (const auto& edge : road.edges) {
    for (int l = 0; l < road.lanes; ++l) {
      const std::string lane = edge + "_" + std::to_string(l);
      const double w = libsumo::Lane::getWidth(lane);
      if (width == 0) width = w;
      if (std::abs(w - width) > 1e-9) {
        throw InputError(source + ": expected lanes of one width, found lane '" + lane + "' of " +
                         number_text(w) + " m beside " + number_text(width) + " m");
      }
    }
  }
  return width;
}

[[noreturn]] void sumo_failed(const std::string& what, const std::exception& e) {
  throw Error("SUMO: " + what + ": " + e.what());
}

}  // namespace

std::unique_ptr<Traffic> make_sumo_traffic(const TrafficRequest& request) {
  return std::make_unique<SumoTraffic>(SumoOptions{request});
}

std::string SumoTraffic::version() {
  // The Debian 1.15 build reports its version without a running simulation.
  return libsumo::Simulation::getVersion().second;  // "SUMO 1.15.0"
}

SumoTraffic::SumoTraffic(const SumoOptions& options) : options_(options) {
  if (g_running) throw Error("SUMO: libsumo runs one simulation per process, and one is running");
  if (!file_exists(options.sumocfg)) {
    throw InputError(options.sumocfg.string() + ": no such SUMO configuration file");
  }
  try {
    libsumo::Simulation::start(sumo_command_line({.use = SumoUse::kCosimulation,
                                                  .sumocfg = options.sumocfg,
                                                  .seed = options.seed,
                                                  .lane_change_steps = options.lane_change_steps}));
  } catch (const std::exception& e) {
    throw InputError(options.sumocfg.string() + ": SUMO could not load the scenario: " + e.what());
  }
  g_running = true;
  try {
    const SumoScenario& scenario = options.scenario;
    road_ = check_ring(describe_network<libsumo::Edge, libsumo::Lane>(), scenario.lanes,
                       options.sumocfg.string());
    const auto types = libsumo::VehicleType::getIDList();
    for (const auto& t : {scenario.car_type, scenario.ego_type}) {
      if (std::find(types.begin(), types.end(), t) == types.end()) {
        throw InputError(options.sumocfg.string() + ": expected a vehicle type '" + t +
                         "' in the route files, found none");
      }
    }
    length_ = libsumo::VehicleType::getLength(scenario.car_type);
    width_ = libsumo::VehicleType::getWidth(scenario.car_type);
    const double ego_length = libsumo::VehicleType::getLength(scenario.ego_type);
    const double ego_width = libsumo::VehicleType::getWidth(scenario.ego_type);
    for (const auto& [what, car, ego] :
         {std::tuple{"length", length_, ego_length}, std::tuple{"width", width_, ego_width}}) {
      if (std::abs(ego - car) > 1e-9) {
        throw InputError(options.sumocfg.string() + ": expected vehicle types '" +
                         scenario.car_type + "' and '" + scenario.ego_type + "' of equal " + what +
                         ", found " + number_text(car) + " m and " + number_text(ego) + " m");
      }
    }
    road_.lane_width_m = lane_width(road_, options.sumocfg.string());
    // ecosim inserts every vehicle itself (issue 19 I): route files that define vehicles or
    // flows would collide with its ids or fill the ring mid-run.
    if (const int expected = libsumo::Simulation::getMinExpectedNumber(); expected > 0) {
      throw InputError(options.sumocfg.string() +
                       ": expected route files with vehicle types only (ecosim inserts every "
                       "vehicle itself), found vehicles or flows to insert (" +
                       std::to_string(expected) + ")");
    }
    for (std::size_t e = 0; e < road_.edges.size(); ++e) {
      routes_.push_back(ring_route_id(road_, e));
      libsumo::Route::add(routes_.back(),
                          ring_route_edges(road_, e, route_laps(road_, options.route_length_m)));
    }
  } catch (...) {
    libsumo::Simulation::close();
    g_running = false;
    throw;
  }
}

SumoTraffic::~SumoTraffic() {
  try {
    libsumo::Simulation::close();
  } catch (...) {  // nothing to do while shutting down
  }
  g_running = false;
}

void SumoTraffic::reset(const std::vector<Placement>& vehicles) {
  try {
    for (const auto& id : libsumo::Vehicle::getIDList()) libsumo::Vehicle::remove(id);
    for (const auto& id : libsumo::Simulation::getPendingVehicles()) libsumo::Vehicle::remove(id);
    ids_.clear();
    last_lane_.clear();
    last_speed_.clear();
    lane_seen_.assign(vehicles.size(), {});
    changing_.assign(vehicles.size(), 0);
    last_lateral_.assign(vehicles.size(), 0.0);
    for (const auto& p : vehicles) {
      ids_.push_back(ecosim::vehicle_id(static_cast<int>(ids_.size())));  // not the member
      const auto [edge, pos] = road_.locate(p.s);
      // Inserted at rest (insertion checks would delay a fast car; SUMO probe), then given its
      // speed at once with setPreviousSpeed.
      libsumo::Vehicle::add(ids_.back(), routes_[edge],
                            p.ego ? options_.scenario.ego_type : options_.scenario.car_type, "now",
                            std::to_string(p.lane), number_text(pos), "0");
      last_lane_.push_back(p.lane);
    }
    libsumo::Simulation::step();
    const auto pending = libsumo::Simulation::getPendingVehicles();
    if (!pending.empty()) {
      throw Error("SUMO: " + std::to_string(pending.size()) +
                  " vehicles could not be inserted (first: '" + pending.front() +
                  "'); are they closer than length + minGap?");
    }
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      const std::string& id = ids_[i];
      libsumo::Vehicle::setSpeedMode(id, 0);
      libsumo::Vehicle::setLaneChangeMode(id, 0);
      libsumo::Vehicle::setPreviousSpeed(id, vehicles[i].speed);
      libsumo::Vehicle::setSpeed(id, vehicles[i].speed);
      last_speed_.push_back(vehicles[i].speed);
    }
  } catch (const libsumo::TraCIException& e) {
    sumo_failed("episode reset", e);
  }
}

std::size_t SumoTraffic::edge_index(const std::string& edge) const {
  for (std::size_t e = 0; e < road_.edges.size(); ++e) {
    if (road_.edges[e] == edge) return e;
  }
  throw Error("SUMO: a vehicle is on edge '" + edge + "', which is not part of the ring");
}

VehicleState SumoTraffic::state(int vehicle) {
  const std::string& id = vehicle_id(vehicle);
  try {
    VehicleState s;
    s.s = wrap_ring(road_.edge_offset_m[edge_index(libsumo::Vehicle::getRoadID(id))] +
                        libsumo::Vehicle::getLanePosition(id),
                    road_.circumference_m);
    s.lane = libsumo::Vehicle::getLaneIndex(id);
    s.speed = libsumo::Vehicle::getSpeed(id);
    s.lateral_m = lateral_offset(vehicle);
    last_lane_[static_cast<std::size_t>(vehicle)] = s.lane;
    return s;
  } catch (const libsumo::TraCIException& e) {
    sumo_failed("reading vehicle '" + id + "'", e);
  }
}

void SumoTraffic::read_states(const std::vector<char>& active, std::vector<VehicleState>& out) {
  if (out.size() < active.size()) out.resize(active.size());
  for (std::size_t i = 0; i < active.size(); ++i) {
    if (!active[i]) continue;
    const std::string& id = ids_[i];
    try {
      // Each getter looks the vehicle up by its id, so a step reads as little as it can (issue 31).
      // - The position on its lane is computed where SUMO's own arithmetic gives it: the vehicle
      //   was read after the step before, is not changing lane, and stays on its lane. In speed
      //   mode 0 SUMO drives exactly the speed last set (probe note: "setSpeed(v): v exactly, for
      //   any value"), and its ballistic update with 1-s steps (MSVehicle::updateState and
      //   getDeltaPos; ecosim always runs --step-length 1, where SPEED2DIST, ACCEL2SPEED and
      //   SPEED2ACCEL multiply or divide by 1.0 exactly) adds v + 0.5 * (v' - v). The same
      //   operations in the same order give the same bits (check_computed_positions, tested).
      // - Else it is read, and the lane with it (getLaneID, and getRoadID and getLaneIndex when
      //   it is another than at the last read): after a lane change was commanded or while one
      //   runs (changing_), at the first read of an episode, and near or past the lane's end.
      // - Never the speed: it is the one last commanded, which command() keeps.
      LaneSeen& seen = lane_seen_[i];
      const double speed = last_speed_[i];
      double pos = 0;
      bool computed = false;
      if (!changing_[i] && !seen.lane_id.empty() && seen.after_step + 1 == steps_) {
        pos = seen.lane_pos_m + (seen.speed_mps + 0.5 * (speed - seen.speed_mps));
        // SUMO moves a car to the next lane once it is past its lane's end: a millimetre's margin
        // reads every car that might be.
        computed = speed >= 0 && seen.speed_mps >= 0 && pos < seen.lane_length_m - 1e-3;
      }
      if (!computed || check_positions_) {
        const double read = libsumo::Vehicle::getLanePosition(id);
        ++calls_.getters;
        if (computed && read != pos) {
          throw Error("SUMO: vehicle '" + id + "' is at " + number_text(read) +
                      " m on its lane, where ecosim computed " + number_text(pos) + " m");
        }
        pos = read;
      }
      if (!computed) {
        std::string lane_id = libsumo::Vehicle::getLaneID(id);
        ++calls_.lane_reads;
        ++calls_.getters;
        if (lane_id != seen.lane_id || lane_id.empty()) {
          const std::size_t edge = edge_index(libsumo::Vehicle::getRoadID(id));
          seen.edge_offset_m = road_.edge_offset_m[edge];
          seen.lane_length_m = road_.edge_length_m[edge];
          seen.index = libsumo::Vehicle::getLaneIndex(id);
          calls_.getters += 2;
          seen.lane_id = std::move(lane_id);
        }
      }
      seen.lane_pos_m = pos;
      seen.speed_mps = speed;
      seen.after_step = steps_;
      VehicleState& s = out[i];
      s.s = wrap_ring(seen.edge_offset_m + pos, road_.circumference_m);
      s.lane = seen.index;
      s.speed = speed;
      s.lateral_m = lateral_offset(static_cast<int>(i));
      last_lane_[i] = s.lane;
    } catch (const libsumo::TraCIException& e) {
      sumo_failed("reading vehicle '" + id + "'", e);
    }
  }
}

double SumoTraffic::lateral_offset(int vehicle) {
  const auto i = static_cast<std::size_t>(vehicle);
  if (!changing_[i]) return 0.0;
  double lat = libsumo::Vehicle::getLateralLanePosition(ids_[i]);
  ++calls_.lateral_reads;
  ++calls_.getters;
  // A change of 2 steps is half a lane per step (measured): snap the rounding of SUMO's
  // arithmetic, so that a car is exactly centred or exactly on the line.
  const double half = 0.5 * road_.lane_width_m;
  if (std::abs(lat) < 1e-6) lat = 0;
  if (std::abs(std::abs(lat) - half) < 1e-6) lat = lat > 0 ? half : -half;
  changing_[i] = lat != 0;
  last_lateral_[i] = lat;
  return lat;
}

VehiclePose SumoTraffic::pose(int vehicle) {
  const std::string& id = vehicle_id(vehicle);
  try {
    const auto p = libsumo::Vehicle::getPosition(id);
    return {p.x, p.y, libsumo::Vehicle::getAngle(id), libsumo::Vehicle::getRoadID(id)};
  } catch (const libsumo::TraCIException& e) {
    sumo_failed("reading vehicle '" + id + "'", e);
  }
}

void SumoTraffic::command(int vehicle, double speed, int lane) {
  const std::string& id = vehicle_id(vehicle);
  // SUMO silently ignores or misreads an out-of-range lane index (probe): never send one.
  if (lane < 0 || lane >= road_.lanes) {
    throw Error("SUMO: lane " + std::to_string(lane) + " does not exist for vehicle '" + id + "'");
  }
  try {
    // A speed set with setSpeed holds until it is set again (libsumo puts it on the vehicle's
    // speed timeline up to the end of time), so sending an unchanged speed again changes nothing
    // in SUMO; skipping it saves a lookup of the vehicle by its id.
    double& last = last_speed_[static_cast<std::size_t>(vehicle)];
    if (speed != last) {
      libsumo::Vehicle::setSpeed(id, speed);
      ++calls_.set_speed;
      last = speed;
    }
    const auto i = static_cast<std::size_t>(vehicle);
    if (lane != last_lane_[i]) {
      if (last_lateral_[i] != 0) {
        // Back to the lane it came from, from the line: SUMO ignores a new changeLane until the
        // change under way ends (measured), so the car is put back at its origin's centre at its
        // position (moveTo keeps the speed), and the request below is turned to that lane so
        // that SUMO does not resume the change.
        const int origin = last_lane_[i] + (last_lateral_[i] > 0 ? 1 : -1);
        if (lane != origin) {
          throw Error("SUMO: vehicle '" + id + "' is changing from lane " + std::to_string(origin) +
                      " to " + std::to_string(last_lane_[i]) +
                      " and can only go on or back, not to lane " + std::to_string(lane));
        }
        const std::string origin_id = libsumo::Vehicle::getRoadID(id) + "_" + std::to_string(lane);
        libsumo::Vehicle::moveTo(id, origin_id, libsumo::Vehicle::getLanePosition(id));
        lane_seen_[i].lane_id.clear();  // moved: read it again
      }
      // 1 step: lands within the step; 2: on the line after one, centred after two (probe).
      libsumo::Vehicle::changeLane(id, lane, options_.lane_change_steps);
      ++calls_.change_lane;
      changing_[i] = 1;
    }
  } catch (const libsumo::TraCIException& e) {
    sumo_failed("commanding vehicle '" + id + "'", e);
  }
}

void SumoTraffic::step() {
  try {
    ++calls_.steps;
    ++steps_;
    libsumo::Simulation::step();
  } catch (const libsumo::TraCIException& e) {
    sumo_failed("step", e);
  }
}

void SumoTraffic::remove(int vehicle) {
  try {
    libsumo::Vehicle::remove(vehicle_id(vehicle));
  } catch (const libsumo::TraCIException& e) {
    sumo_failed("removing vehicle '" + vehicle_id(vehicle) + "'", e);
  }
}

int SumoTraffic::index_of(const std::string& id) const {
  const int i = vehicle_index(id);
  return i < static_cast<int>(ids_.size()) ? i : -1;
}

std::vector<std::pair<int, int>> SumoTraffic::reported_collisions() {
  std::vector<std::pair<int, int>> out;
  ++calls_.collision_reports;
  for (const auto& c : libsumo::Simulation::getCollisions()) {
    const int a = index_of(c.collider), b = index_of(c.victim);
    if (a >= 0 && b >= 0) out.emplace_back(a, b);
  }
  return out;
}

}  // namespace ecosim
