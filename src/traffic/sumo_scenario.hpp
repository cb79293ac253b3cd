#pragma once
// What ecosim tells SUMO about the scenario, for both SUMO APIs: libsumo for runs (src/sumo) and
// libtraci for replay (src/replay). Their headers cannot share a translation unit, so this header
// holds plain values only: the lanes and vehicle types a scenario must have, the vehicle ids, the
// ring routes vehicles are inserted on, and the SUMO command line.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "traffic/ring_road.hpp"

namespace ecosim {

// What the scenario's files must provide (checked when SUMO starts).
struct SumoScenario {
  int lanes = 3;
  std::string car_type = "car";  // vType of the other cars
  std::string ego_type = "ego";  // vType of the ego; the same length as car_type
};

// Laps a ring route covers at least: 200 s at 27.22 m/s is 5.4 km; far more than the paper's
// episodes drive. Longer episodes get longer routes (route_laps): a vehicle at the end of its
// route leaves the simulation, and an episode of 1,200 s failed half-way with "Vehicle 'car0' is
// not known".
inline constexpr int kRouteLaps = 40;
// The laps a route needs to cover `distance_m` from anywhere on the ring, and never fewer than
// kRouteLaps.
int route_laps(const RingRoad& road, double distance_m);

// SUMO id of the vehicle at `index` in an episode's placement list (the ego is index 0): "ego",
// then "car0", "car1", ...
std::string vehicle_id(int index);
// The index whose vehicle_id is `id`, or -1 for an id ecosim does not give.
int vehicle_index(std::string_view id);

// The route that starts at the beginning of edge `edge` (an index into road.edges) and goes
// `laps` times round the ring: its id and its edges in driving order.
std::string ring_route_id(const RingRoad& road, std::size_t edge);
std::vector<std::string> ring_route_edges(const RingRoad& road, std::size_t edge,
                                          int laps = kRouteLaps);

enum class SumoUse {
  kCosimulation,  // libsumo in-process: ecosim commands every vehicle (spec section 1)
  kReplay,        // libtraci: stored poses are put back with moveToXY, optionally in sumo-gui
};

struct SumoLaunch {
  SumoUse use = SumoUse::kCosimulation;
  std::filesystem::path sumocfg{};
  std::uint64_t seed = 0;  // co-simulation: SUMO's --seed; fully commanded runs do not depend on it
  int lane_change_steps = 2;  // co-simulation: --lanechange.duration (1: within the step)
  // Replay only:
  bool gui = false;  // sumo-gui instead of sumo
  int gui_delay_ms = 100;
  std::filesystem::path gui_settings{};  // sumo-gui view settings; none when empty
};

// The program and options to start SUMO with, after the user's .sumocfg. Co-simulation: 1 s
// ballistic steps, physical-overlap collisions reported but not acted on, no teleports, lane
// changes of lane_change_steps steps (spec section 1, SUMO probe). Replay: 1 s steps, no collision
// handling and no teleports (positions come from the record).
std::vector<std::string> sumo_command_line(const SumoLaunch& launch);

}  // namespace ecosim
