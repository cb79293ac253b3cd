#include "driving/neighbours.hpp"

#include <limits>

namespace ecosim {

NeighbourScan scan_neighbours(const std::vector<VehicleState>& states,
                              const std::vector<char>& active, int self, const RingRoad& road,
                              double L, double horizon_m) {
  const double C = road.circumference_m;
  const VehicleState& me = states[static_cast<std::size_t>(self)];
  constexpr double kNone = std::numeric_limits<double>::infinity();
  // Centre-to-centre distance ahead (>= 0) and behind (> 0) of the nearest car in each slot.
  std::array<double, kNeighbourCount> best;
  best.fill(kNone);
  std::array<int, kNeighbourCount> who{};
  NeighbourScan out;
  for (std::size_t j = 0; j < states.size(); ++j) {
    if (!active[j] || static_cast<int>(j) == self) continue;
    const VehicleState& o = states[j];
    const int side = o.lane - me.lane;  // +1 left, -1 right
    if (side < -1 || side > 1) continue;
    // Equal lengths: front-to-front distance equals centre-to-centre distance.
    const double ahead = wrap_ring(o.s - me.s, C);  // [0, C)
    const double behind = ahead > 0 ? C - ahead : kNone;
    auto consider = [&](Neighbour slot, double d) {
      const auto k = static_cast<std::size_t>(slot);
      if (d < best[k]) {
        best[k] = d;
        who[k] = static_cast<int>(j);
      }
    };
    if (side == 0) {
      consider(Neighbour::Front, ahead);
    } else {
      if (ahead < L || behind < L) (side > 0 ? out.left_overlap : out.right_overlap) = true;
      consider(side > 0 ? Neighbour::FrontLeft : Neighbour::FrontRight, ahead);
      consider(side > 0 ? Neighbour::RearLeft : Neighbour::RearRight, behind);
    }
  }
  for (int k = 0; k < kNeighbourCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (best[i] == kNone) continue;
    const double gap = best[i] - L;
    if (gap > horizon_m) continue;
    const VehicleState& o = states[static_cast<std::size_t>(who[i])];
    const bool is_rear =
        k == static_cast<int>(Neighbour::RearLeft) || k == static_cast<int>(Neighbour::RearRight);
    out.n[i] = {true, gap, is_rear ? me.speed - o.speed : o.speed - me.speed};
  }
  return out;
}

}  // namespace ecosim
