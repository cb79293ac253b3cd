#pragma once
// Episodes set by hand for the loop's tests on the fake traffic: the shipped vehicle's powertrain
// and a spec of given placements and levels (placements[0] the ego, at SOC 60 %).
#include <utility>
#include <vector>

#include "config/vehicle_file.hpp"
#include "experiment/episode_setup.hpp"

namespace ecosim::test {

inline const BevParams& leaf() {
  static const VehicleFile v = load_vehicle_file(default_vehicle_path());
  return v.params;
}

inline EpisodeSpec hand_spec(std::vector<Placement> p, std::vector<int> levels) {
  EpisodeSpec e;
  e.cars = static_cast<int>(p.size()) - 1;
  e.soc_start_pct = 60;
  e.placements = std::move(p);
  e.levels = std::move(levels);
  return e;
}

}  // namespace ecosim::test
