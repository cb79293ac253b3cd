#include "traffic/sumo_scenario.hpp"

#include <charconv>
#include <cmath>

namespace ecosim {
namespace {
constexpr std::string_view kEgoId = "ego";
constexpr std::string_view kCarPrefix = "car";
}  // namespace

std::string vehicle_id(int index) {
  return index == 0 ? std::string(kEgoId) : std::string(kCarPrefix) + std::to_string(index - 1);
}

int vehicle_index(std::string_view id) {
  if (id == kEgoId) return 0;
  if (!id.starts_with(kCarPrefix)) return -1;
  const std::string_view digits = id.substr(kCarPrefix.size());
  int car = -1;
  const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), car);
  if (err != std::errc() || end != digits.data() + digits.size() || car < 0) return -1;
  // "car07" or "car+1" are not ids ecosim gives.
  if (digits != std::to_string(car)) return -1;
  return car + 1;
}

std::string ring_route_id(const RingRoad& road, std::size_t edge) {
  return "ecosim_from_" + road.edges[edge];
}

int route_laps(const RingRoad& road, double distance_m) {
  // One lap more for the start anywhere on the first lap.
  const double laps = std::ceil(distance_m / road.circumference_m) + 1;
  return laps > kRouteLaps ? static_cast<int>(laps) : kRouteLaps;
}

std::vector<std::string> ring_route_edges(const RingRoad& road, std::size_t edge, int laps) {
  const std::size_t m = road.edges.size();
  const std::size_t n = m * static_cast<std::size_t>(laps);
  std::vector<std::string> edges;
  edges.reserve(n);
  for (std::size_t k = 0; k < n; ++k) edges.push_back(road.edges[(edge + k) % m]);
  return edges;
}

std::vector<std::string> sumo_command_line(const SumoLaunch& launch) {
  const bool replay = launch.use == SumoUse::kReplay;
  // Both uses: 1 s steps, no teleports (SUMO would move a vehicle ecosim placed), quiet output.
  std::vector<std::string> cmd = {replay && launch.gui ? "sumo-gui" : "sumo",
                                  "-c",
                                  launch.sumocfg.string(),
                                  "--step-length",
                                  "1",
                                  "--time-to-teleport",
                                  "-1",
                                  "--no-step-log",
                                  "true",
                                  "--no-warnings",
                                  "true"};
  if (!replay) {
    cmd.insert(cmd.end(),
               {"--step-method.ballistic", "true", "--collision.action", "warn",
                "--collision.mingap-factor", "0", "--collision.check-junctions", "true",
                // 0 and 1 both land within the step (probe); 2 moves the car half
                // a lane per step, exactly (measured, docs/cosim.md)
                "--lanechange.duration",
                launch.lane_change_steps > 1 ? std::to_string(launch.lane_change_steps) : "0",
                "--emergencydecel.warning-threshold", "1000", "--duration-log.disable", "true",
                "--seed", std::to_string(launch.seed % 2147483647u)});
    return cmd;
  }
  cmd.insert(cmd.end(), {"--collision.action", "none"});
  if (launch.gui) {
    cmd.insert(cmd.end(), {"--start", "true", "--quit-on-end", "true", "--delay",
                           std::to_string(launch.gui_delay_ms), "--window-size", "1280,900"});
    if (!launch.gui_settings.empty()) {
      cmd.insert(cmd.end(), {"--gui-settings-file", launch.gui_settings.string()});
    }
  }
  return cmd;
}

}  // namespace ecosim
