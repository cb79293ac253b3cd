#include "experiment/episode_setup.hpp"

#include <cmath>

#include "util/errors.hpp"

namespace ecosim {

EpisodeSpec draw_episode(const ExperimentConfig& c, const RingRoad& road, double L, int index,
                         Rng& rng) {
  EpisodeSpec e;
  e.index = index;
  e.cars = c.cars_min +
           static_cast<int>(rng.below(static_cast<std::uint64_t>(c.cars_max - c.cars_min + 1)));
  e.levels.push_back(kEgoLevel);
  for (int i = 0; i < e.cars; ++i) {
    const double u = rng.uniform();
    e.levels.push_back(u < c.mix[0] ? 0 : (u < c.mix[0] + c.mix[1] ? 1 : 2));
  }
  e.soc_start_pct = rng.uniform(c.soc_start_min_pct, c.soc_start_max_pct);
  const double spacing = L + c.initial_min_gap_m;
  constexpr int kAttempts = 100000;
  for (int i = 0; i <= e.cars; ++i) {
    Placement p;
    p.ego = i == 0;
    int attempt = 0;
    for (;; ++attempt) {
      if (attempt == kAttempts) {
        throw InputError(c.file.string() + ": cannot place " + std::to_string(e.cars + 1) +
                         " vehicles on the ring with a bumper gap of " +
                         std::to_string(c.initial_min_gap_m) +
                         " m (traffic.cars, initial_state.min_gap_m)");
      }
      p.lane = static_cast<int>(rng.below(static_cast<std::uint64_t>(road.lanes)));
      p.s = rng.uniform(0, road.circumference_m);
      bool fits = true;
      for (const auto& q : e.placements) {
        if (q.lane == p.lane && std::abs(ring_delta(q.s, p.s, road.circumference_m)) < spacing) {
          fits = false;
          break;
        }
      }
      if (fits) break;
    }
    p.speed = rng.uniform(c.initial_speed_min_mps, c.initial_speed_max_mps);
    e.placements.push_back(p);
  }
  return e;
}

}  // namespace ecosim
