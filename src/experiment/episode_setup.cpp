#include "experiment/episode_setup.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "util/errors.hpp"
#include "util/number_text.hpp"

namespace ecosim {
namespace {

int lane_capacity(const RingRoad& road, double spacing) {
  return static_cast<int>(std::floor(road.circumference_m / spacing));
}

std::string capacity_error(const ExperimentConfig& c, int vehicles, int capacity) {
  return c.file.string() + ": traffic.cars: expected at most " + std::to_string(capacity - 1) +
         " cars (with the ego, " + std::to_string(capacity) +
         " vehicles fit on the ring with bumper gaps of initial_state.min_gap_m = " +
         number_text(c.initial_min_gap_m) + " m), found " + std::to_string(vehicles - 1);
}

// Every vehicle's lane and position by a method that succeeds whenever they fit: each vehicle
// in turn takes a lane at random among those not yet full; on a lane of k vehicles, k points
// drawn uniformly on the ring shortened by k spacings, sorted, each moved on by one spacing per
// vehicle before it, then the lane turned by a random angle.
void place_spread(EpisodeSpec& e, const RingRoad& road, double spacing, Rng& rng) {
  const int n = static_cast<int>(e.placements.size());
  const int cap = lane_capacity(road, spacing);
  std::vector<std::vector<int>> on_lane(static_cast<std::size_t>(road.lanes));
  for (int i = 0; i < n; ++i) {
    std::vector<int> open;
    for (int l = 0; l < road.lanes; ++l) {
      if (static_cast<int>(on_lane[static_cast<std::size_t>(l)].size()) < cap) open.push_back(l);
    }
    const int lane = open[rng.below(open.size())];
    on_lane[static_cast<std::size_t>(lane)].push_back(i);
    e.placements[static_cast<std::size_t>(i)].lane = lane;
  }
  const double c = road.circumference_m;
  for (const auto& ids : on_lane) {
    const auto k = static_cast<double>(ids.size());
    std::vector<double> u;
    for (std::size_t j = 0; j < ids.size(); ++j) u.push_back(rng.uniform(0, c - k * spacing));
    std::sort(u.begin(), u.end());
    const double turn = rng.uniform(0, c);
    for (std::size_t j = 0; j < ids.size(); ++j) {
      e.placements[static_cast<std::size_t>(ids[j])].s =
          wrap_ring(u[j] + static_cast<double>(j) * spacing + turn, c);
    }
  }
}

// Whether a vehicle could still be placed: some lane is empty or has a gap between neighbours of
// more than two spacings. If not, drawing positions could only fail (100,000 times).
bool room_left(const std::vector<Placement>& placed, const RingRoad& road, double spacing) {
  for (int lane = 0; lane < road.lanes; ++lane) {
    std::vector<double> s;
    for (const auto& p : placed) {
      if (p.lane == lane) s.push_back(p.s);
    }
    if (s.empty()) return true;
    std::sort(s.begin(), s.end());
    for (std::size_t j = 0; j < s.size(); ++j) {
      const double next = j + 1 < s.size() ? s[j + 1] : s.front() + road.circumference_m;
      if (next - s[j] > 2 * spacing) return true;
    }
  }
  return false;
}

}  // namespace

int ring_capacity(const RingRoad& road, double vehicle_length_m, double min_gap_m) {
  return road.lanes * lane_capacity(road, vehicle_length_m + min_gap_m);
}

void check_ring_capacity(const ExperimentConfig& c, const RingRoad& road, double vehicle_length_m) {
  const int capacity = ring_capacity(road, vehicle_length_m, c.initial_min_gap_m);
  if (c.cars_max + 1 > capacity) throw InputError(capacity_error(c, c.cars_max + 1, capacity));
}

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
  const int capacity = ring_capacity(road, L, c.initial_min_gap_m);
  if (e.cars + 1 > capacity) throw InputError(capacity_error(c, e.cars + 1, capacity));
  constexpr int kAttempts = 100000;
  bool jammed = false;
  for (int i = 0; i <= e.cars; ++i) {
    Placement p;
    p.ego = i == 0;
    int attempt = 0;
    jammed = !room_left(e.placements, road, spacing);
    for (; !jammed; ++attempt) {
      if (attempt == kAttempts) {
        jammed = true;
        break;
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
    if (jammed) break;
    p.speed = rng.uniform(c.initial_speed_min_mps, c.initial_speed_max_mps);
    e.placements.push_back(p);
  }
  if (jammed) {
    e.placements.assign(static_cast<std::size_t>(e.cars + 1), Placement{});
    e.placements[0].ego = true;
    place_spread(e, road, spacing, rng);
    for (Placement& p : e.placements) {
      p.speed = rng.uniform(c.initial_speed_min_mps, c.initial_speed_max_mps);
    }
  }
  return e;
}

}  // namespace ecosim
