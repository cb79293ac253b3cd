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
// bumper gap >= min_gap) and speed, in that order, from `rng`. Positions are drawn one vehicle
// at a time and redrawn where they collide; that jams at about 71 cars on the shipped ring
// (random sequential placement fills about three quarters of a lane), so when a vehicle finds
// no room within 100,000 draws the whole placement is drawn anew by a method that cannot fail
// (lanes up to their capacity, then evenly random gaps on each lane). Episodes the first method
// places are unchanged. Throws InputError if the vehicles cannot fit (ring_capacity).
EpisodeSpec draw_episode(const ExperimentConfig& c, const RingRoad& road, double vehicle_length_m,
                         int index, Rng& rng);

// How many vehicles of length L fit on the ring with bumper gaps of at least `min_gap_m`.
int ring_capacity(const RingRoad& road, double vehicle_length_m, double min_gap_m);
// Throws InputError (naming traffic.cars and initial_state.min_gap_m) unless the largest n_c
// plus the ego fits: checked before any work.
void check_ring_capacity(const ExperimentConfig& c, const RingRoad& road, double vehicle_length_m);

}  // namespace ecosim
