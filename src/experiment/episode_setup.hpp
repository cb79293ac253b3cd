#pragma once
// The random start of an episode (spec section 1): all of it drawn from the episode's own
// generator, Rng::for_stream(run seed, episode index), so that episode k is the same whatever the
// order of episodes or the process that runs it.
#include <cstdint>
#include <vector>

#include "experiment/experiment_config.hpp"
#include "traffic/traffic.hpp"
#include "util/rng.hpp"

namespace ecosim {

inline constexpr int kEgoLevel = -1;  // the level recorded for the ego

struct EpisodeSpec {
  int index = 0;
  int cars = 0;  // n_c
  double soc_start_pct = 0;
  std::vector<Placement> placements;  // placements[0] is the ego
  std::vector<int> levels;            // per vehicle: kEgoLevel for the ego, else 0, 1 or 2
};

// Draws n_c, each car's level, the ego's SOC, then every vehicle's lane, position (same-lane
// bumper gap >= min_gap) and speed, in that order, from `rng`.
EpisodeSpec draw_episode(const ExperimentConfig& c, const RingRoad& road, double vehicle_length_m,
                         int index, Rng& rng);

}  // namespace ecosim
