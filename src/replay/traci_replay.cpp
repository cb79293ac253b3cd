#include "replay/traci_replay.hpp"

#include <libsumo/libtraci.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "replay/sumo_process.hpp"
#include "traffic/network_description.hpp"
#include "util/errors.hpp"
#include "util/number_text.hpp"

namespace ecosim {
namespace {

RingRoad discover_ring(const std::filesystem::path& cfg, int lanes) {
  return check_ring(describe_network<libtraci::Edge, libtraci::Lane>(), lanes, cfg.string());
}

void add_vehicle(const StoredPose& p, const RingRoad& road, const std::vector<std::string>& routes,
                 const SumoScenario& scenario) {
  std::size_t edge = 0;
  while (edge < road.edges.size() && road.edges[edge] != p.edge) ++edge;
  if (edge == road.edges.size())
    throw Error("replay: stored edge '" + p.edge + "' is not on the ring");
  const double pos = std::max(0.0, p.ring_pos_m - road.edge_offset_m[edge]);
  const std::string id = vehicle_id(p.vehicle);
  libtraci::Vehicle::add(id, routes[edge], p.level < 0 ? scenario.ego_type : scenario.car_type,
                         "now", std::to_string(p.lane), number_text(pos), "0");
  const int* c = p.level < 0 ? kEgoColour : kLevelColour[std::clamp(p.level, 0, 2)];
  libtraci::Vehicle::setColor(id, libsumo::TraCIColor(c[0], c[1], c[2]));
}

// A window outside the episode would replay nothing and succeed: an error instead.
void check_window(const StoredEpisode& e, const ReplayOptions& o) {
  if (o.begin_s > e.steps || (o.end_s >= 0 && (o.end_s > e.steps || o.end_s < o.begin_s))) {
    throw InputError("replay: --begin " + std::to_string(o.begin_s) +
                     (o.end_s >= 0 ? " --end " + std::to_string(o.end_s) : "") +
                     ": expected 0 <= begin <= end <= " + std::to_string(e.steps) +
                     " (the episode's " + std::to_string(e.steps) + " steps)");
  }
}

// The ring's routes, one from each edge, and the vehicles of the first step on them, driven only
// by moveToXY from then on.
void place_first_step(const StoredEpisode& e, const ReplayOptions& o, const RingRoad& road,
                      const std::vector<StoredPose>& first) {
  std::vector<std::string> routes;
  for (std::size_t k = 0; k < road.edges.size(); ++k) {
    routes.push_back(ring_route_id(road, k));
    // Stored speeds never exceed 100 m/s, the upper bound of kinematics.speed_max_mps.
    libtraci::Route::add(routes.back(),
                         ring_route_edges(road, k, route_laps(road, 100.0 * e.steps)));
  }
  for (const auto& p : first) add_vehicle(p, road, routes, o.scenario);
  libtraci::Simulation::step();
  for (const auto& p : first) {
    libtraci::Vehicle::setSpeedMode(vehicle_id(p.vehicle), 0);
    libtraci::Vehicle::setLaneChangeMode(vehicle_id(p.vehicle), 0);
  }
}

// What each replayed step does besides moving the vehicles: follow the ego in the view, check
// the positions against the stored ones, take screenshots.
class ReplayView {
 public:
  ReplayView(const ReplayOptions& o, double lane_width, ReplayReport& report)
      : o_(o), lane_width_(lane_width), report_(report) {
    if (!o_.headless) libtraci::GUI::setZoom("View #0", o_.zoom);
    if (!o_.screenshots.empty()) std::filesystem::create_directories(o_.screenshots);
  }

  // Follows the ego by centring the view on it every step (trackVehicle alone did not keep it in
  // the middle of screenshots under Xvfb).
  void follow(const std::vector<StoredPose>& poses) const {
    if (o_.headless) return;
    for (const auto& p : poses) {
      if (p.vehicle == 0) libtraci::GUI::setOffset("View #0", p.x, p.y);
    }
  }

  void check(const std::vector<StoredPose>& poses) const {
    if (!o_.verify) return;
    for (const auto& p : poses) {
      const std::string id = vehicle_id(p.vehicle);
      const auto xy = libtraci::Vehicle::getPosition(id);
      report_.max_position_error_m =
          std::max(report_.max_position_error_m, std::hypot(xy.x - p.x, xy.y - p.y));
      // A car in the middle of a lane change of 2 s has its centre on the lane line, where
      // moveToXY may map it to either lane: there the lane beside the recorded one matches too
      // (the position itself is checked above).
      const int lane = libtraci::Vehicle::getLaneIndex(id);
      const bool on_line = std::abs(lane - p.lane) == 1 &&
                           std::abs(std::abs(libtraci::Vehicle::getLateralLanePosition(id)) -
                                    0.5 * lane_width_) < 0.01;
      if (lane != p.lane && !on_line) ++report_.lane_mismatches;
    }
  }

  void shoot(int step) const {
    if (o_.screenshots.empty() || o_.headless) return;
    char name[32];
    std::snprintf(name, sizeof name, "step_%04d.png", step);
    libtraci::GUI::screenshot("View #0", std::filesystem::absolute(o_.screenshots / name).string());
    ++report_.screenshots;
  }

 private:
  const ReplayOptions& o_;
  double lane_width_;
  ReplayReport& report_;
};

// One stored step: vehicles removed after a collision have no rows from the next step on; the
// others are moved to their stored poses, which take effect during the simulation step.
void replay_step(const std::vector<StoredPose>& prev, const std::vector<StoredPose>& now) {
  for (const auto& p : prev) {
    bool still = false;
    for (const auto& q : now) still = still || q.vehicle == p.vehicle;
    if (!still) libtraci::Vehicle::remove(vehicle_id(p.vehicle));
  }
  for (const auto& p : now) {
    libtraci::Vehicle::moveToXY(vehicle_id(p.vehicle), p.edge, p.lane, p.x, p.y, p.angle, 2);
  }
}

}  // namespace

ReplayReport replay_episode(const StoredEpisode& e, const ReplayOptions& o) {
  check_window(e, o);
  const int first = o.begin_s;
  const int last = o.end_s < 0 ? e.steps : o.end_s;
  const std::vector<std::string> cmd = sumo_command_line({.use = SumoUse::kReplay,
                                                          .sumocfg = e.sumocfg,
                                                          .gui = !o.headless,
                                                          .gui_delay_ms = o.delay_ms,
                                                          .gui_settings = o.gui_settings});
  // The sumo binaries validate their XML against the schemas under SUMO_HOME (libsumo does not).
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  SumoProcess sumo(cmd);
  sumo.connect();
  ReplayReport report;
  const auto poses_at = [&e](int step) -> const std::vector<StoredPose>& {
    return e.poses[static_cast<std::size_t>(step)];
  };
  try {
    const RingRoad road = discover_ring(e.sumocfg, o.scenario.lanes);
    place_first_step(e, o, road, poses_at(first));
    report.vehicles = static_cast<int>(poses_at(first).size());
    const ReplayView view(o, libtraci::Lane::getWidth(road.edges.front() + "_0"), report);
    view.follow(poses_at(first));
    view.check(poses_at(first));
    view.shoot(first);
    for (int step = first + 1; step <= last; ++step) {
      replay_step(poses_at(step - 1), poses_at(step));
      view.follow(poses_at(step));
      libtraci::Simulation::step();  // moveToXY takes effect during this step
      view.check(poses_at(step));
      ++report.steps;
      if ((step - first) % std::max(1, o.every) == 0 || step == last) view.shoot(step);
    }
    // sumo-gui writes a screenshot at the end of the following step.
    if (report.screenshots > 0) libtraci::Simulation::step();
    libtraci::Simulation::close();
  } catch (const libsumo::TraCIException& ex) {
    try {
      libtraci::Simulation::close();
    } catch (...) {
    }
    throw Error(std::string("replay: SUMO: ") + ex.what());
  }
  return report;
}

}  // namespace ecosim
