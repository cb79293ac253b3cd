#include "driving/collisions.hpp"

#include <cmath>
#include <cstdint>

namespace ecosim {

std::string_view collision_kind_name(CollisionKind k) {
  switch (k) {
    case CollisionKind::RearEnd:
      return "rear_end";
    case CollisionKind::Merge:
      return "merge";
    case CollisionKind::LaneSwap:
      return "lane_swap";
    case CollisionKind::PassThrough:
      return "pass_through";
  }
  return "unknown";
}

namespace {

// A lane the vehicle occupied at the end of the step: its new lane, and its old one if it moved.
bool occupies(const VehicleState& before, const VehicleState& after, int lane) {
  return after.lane == lane || before.lane == lane;
}

int shared_lane(const VehicleState& b1, const VehicleState& a1, const VehicleState& b2,
                const VehicleState& a2) {
  // Prefer the lane they end up sharing, then any lane one of them left.
  for (int lane : {a1.lane, a2.lane, b1.lane, b2.lane}) {
    if (occupies(b1, a1, lane) && occupies(b2, a2, lane)) return lane;
  }
  return -1;
}

// The lanes a vehicle occupied during the step as bits; all bits for a lane index that does not
// fit, so that such a pair gets the full check.
std::uint64_t lane_bits(const VehicleState& before, const VehicleState& after) {
  const auto bit = [](int lane) {
    return lane >= 0 && lane < 64 ? std::uint64_t{1} << lane : ~std::uint64_t{0};
  };
  return bit(before.lane) | bit(after.lane);
}

}  // namespace

std::vector<Collision> detect_collisions(const std::vector<VehicleState>& before,
                                         const std::vector<VehicleState>& after,
                                         const std::vector<char>& active, const RingRoad& road,
                                         double L) {
  const double C = road.circumference_m;
  std::vector<Collision> out;
  const int n = static_cast<int>(after.size());
  // A quick test before shared_lane: pairs that never shared a lane are most pairs.
  std::vector<std::uint64_t> bits(after.size());
  for (std::size_t i = 0; i < after.size(); ++i) bits[i] = lane_bits(before[i], after[i]);
  for (int i = 0; i < n; ++i) {
    if (!active[static_cast<std::size_t>(i)]) continue;
    const VehicleState& bi = before[static_cast<std::size_t>(i)];
    const VehicleState& ai = after[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < n; ++j) {
      if (!active[static_cast<std::size_t>(j)]) continue;
      if ((bits[static_cast<std::size_t>(i)] & bits[static_cast<std::size_t>(j)]) == 0) continue;
      const VehicleState& bj = before[static_cast<std::size_t>(j)];
      const VehicleState& aj = after[static_cast<std::size_t>(j)];
      const int lane = shared_lane(bi, ai, bj, aj);
      if (lane < 0) continue;
      const bool moved_i = ai.lane != bi.lane;
      const bool moved_j = aj.lane != bj.lane;
      const double d_after = ring_delta(ai.s, aj.s, C);
      if (std::abs(d_after) < L) {
        CollisionKind kind = CollisionKind::RearEnd;
        if (moved_i && moved_j && ai.lane == bj.lane && aj.lane == bi.lane) {
          kind = CollisionKind::LaneSwap;
        } else if (moved_i || moved_j) {
          kind = CollisionKind::Merge;
        }
        out.push_back({i, j, kind, lane});
        continue;
      }
      // Pass-through: in one lane both before and after the step, and the order reversed. Speeds
      // are far below C / 4 per step, so the shortest signed distance tells the order.
      if (bi.lane == bj.lane && ai.lane == aj.lane && ai.lane == bi.lane) {
        const double d_before = ring_delta(bi.s, bj.s, C);
        const bool near = std::abs(d_before) < 0.25 * C && std::abs(d_after) < 0.25 * C;
        if (near && (d_before > 0) != (d_after > 0)) {
          out.push_back({i, j, CollisionKind::PassThrough, ai.lane});
        }
      }
    }
  }
  return out;
}

}  // namespace ecosim
