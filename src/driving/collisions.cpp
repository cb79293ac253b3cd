#include "driving/collisions.hpp"

#include <algorithm>
#include <bit>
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

// Bits of the lanes a footprint overlaps; all bits for a lane index that does not fit, so that such
// a pair gets the full check.
std::uint64_t lane_bits(const VehicleState& v) {
  const auto bit = [](int lane) {
    return lane >= 0 && lane < 64 ? std::uint64_t{1} << lane : ~std::uint64_t{0};
  };
  return bit(v.lane) | (changing_lane(v) ? bit(other_lane(v)) : 0);
}

// The lowest lane both overlap at the end, else at the start, else any either overlapped.
int shared_lane(const VehicleState& b1, const VehicleState& a1, const VehicleState& b2,
                const VehicleState& a2) {
  for (std::uint64_t common : {lane_bits(a1) & lane_bits(a2), lane_bits(b1) & lane_bits(b2),
                               (lane_bits(a1) | lane_bits(b1)) & (lane_bits(a2) | lane_bits(b2))}) {
    if (common != 0 && common != ~std::uint64_t{0}) return std::countr_zero(common);
  }
  return a1.lane;
}

}  // namespace

std::vector<Collision> detect_collisions(const std::vector<VehicleState>& before,
                                         const std::vector<VehicleState>& after,
                                         const std::vector<char>& active, const RingRoad& road,
                                         double L, double w) {
  const double C = road.circumference_m;
  const double W = road.lane_width_m;
  std::vector<Collision> out;
  // A quick test first: footprints that overlap laterally overlap a common lane, and pairs that
  // never shared a lane during the step are most pairs. The active vehicles' lane bits and ring
  // positions side by side, kept between calls (the loop checks every step; issue 31).
  struct Probe {
    std::uint64_t bits;
    double s_before, s_after;
    int index;
  };
  thread_local std::vector<Probe> probes;
  probes.clear();
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (!active[i]) continue;
    probes.push_back(
        {lane_bits(before[i]) | lane_bits(after[i]), before[i].s, after[i].s, static_cast<int>(i)});
  }
  const std::size_t m = probes.size();
  const auto check_pair = [&](const Probe& P, const Probe& Q) {
    if ((P.bits & Q.bits) == 0) return;
    const int i = P.index;
    const VehicleState& bi = before[static_cast<std::size_t>(i)];
    const VehicleState& ai = after[static_cast<std::size_t>(i)];
    const double ds_before = ring_delta(P.s_before, Q.s_before, C);
    const double ds_after = ring_delta(P.s_after, Q.s_after, C);
    // Apart by a length or more at both ends, in the same order: no overlap at the end, none
    // midway (the mean of two distances beyond L on one side is beyond L) and no pass. Most
    // pairs that shared a lane end here, before the lateral arithmetic.
    if (std::abs(ds_before) >= L && std::abs(ds_after) >= L && (ds_before > 0) == (ds_after > 0)) {
      return;
    }
    const int j = Q.index;
    const VehicleState& bj = before[static_cast<std::size_t>(j)];
    const VehicleState& aj = after[static_cast<std::size_t>(j)];
    const double dy_before = lateral_position_m(bj, W) - lateral_position_m(bi, W);
    const double dy_after = lateral_position_m(aj, W) - lateral_position_m(ai, W);
    // Speeds are far below C / 4 per step, so the shortest signed distances tell the order.
    const bool near = std::abs(ds_before) < 0.25 * C && std::abs(ds_after) < 0.25 * C;
    const bool at_end = std::abs(ds_after) < L && std::abs(dy_after) < w;
    // Pass-through: side by side laterally at the start and at the end, no overlap at the end,
    // and the order reversed.
    if (!at_end && near && std::abs(dy_before) < w && std::abs(dy_after) < w &&
        (ds_before > 0) != (ds_after > 0)) {
      out.push_back({i, j, CollisionKind::PassThrough, shared_lane(bi, ai, bj, aj)});
      return;
    }
    const bool at_middle = near && std::abs(0.5 * (ds_before + ds_after)) < L &&
                           std::abs(0.5 * (dy_before + dy_after)) < w;
    if (!at_end && !at_middle) return;
    const bool moved_i = lateral_position_m(ai, W) != lateral_position_m(bi, W);
    const bool moved_j = lateral_position_m(aj, W) != lateral_position_m(bj, W);
    CollisionKind kind = CollisionKind::RearEnd;
    if (moved_i && moved_j && dy_before * dy_after < 0) {
      kind = CollisionKind::LaneSwap;
    } else if (moved_i || moved_j) {
      kind = CollisionKind::Merge;
    }
    out.push_back({i, j, kind, shared_lane(bi, ai, bj, aj)});
  };
  // Only pairs whose paths over the step come within a car length can collide: any other pair is
  // apart by L or more at both ends in the same order, or (nearly opposite on the ring) not near
  // at all, and check_pair adds nothing for it. Each vehicle's path, widened by L / 2 (and a
  // millimetre for rounding) at both ends, is an arc of the ring; a sweep over the arcs sorted by
  // their start finds the pairs of arcs that meet, about one per vehicle instead of m (m - 1) / 2
  // pairs (issue 31). They are checked in the order of the full loop, so the output is the same.
  struct Arc {
    double lo, len;
    std::uint32_t probe;
  };
  thread_local std::vector<Arc> arcs;
  thread_local std::vector<std::uint64_t> pairs;
  // The arcs in the order of the last call, which is nearly this call's: cars seldom pass one
  // another, so an insertion sort has little to do.
  if (arcs.size() != m) {
    arcs.resize(m);
    for (std::size_t k = 0; k < m; ++k) arcs[k].probe = static_cast<std::uint32_t>(k);
  }
  pairs.clear();
  const double margin = 0.5 * L + 1e-3;
  bool sweep = C > 0 && L >= 0;
  for (std::size_t k = 0; k < m && sweep; ++k) {
    const Probe& P = probes[arcs[k].probe];
    sweep = P.s_before >= 0 && P.s_before < C && P.s_after >= 0 && P.s_after < C;  // not NaN
    const double d = ring_delta(P.s_before, P.s_after, C);
    arcs[k].len = std::abs(d) + 2 * margin;
    sweep = sweep && arcs[k].len < 0.25 * C;
    arcs[k].lo = wrap_ring(P.s_before + std::min(0.0, d) - margin, C);
  }
  if (!sweep) {
    for (std::size_t pi = 0; pi < m; ++pi) {
      for (std::size_t pj = pi + 1; pj < m; ++pj) check_pair(probes[pi], probes[pj]);
    }
    return out;
  }
  for (std::size_t k = 1; k < m; ++k) {
    const Arc a = arcs[k];
    std::size_t q = k;
    for (; q > 0 && arcs[q - 1].lo > a.lo; --q) arcs[q] = arcs[q - 1];
    arcs[q] = a;
  }
  for (std::size_t k = 0; k < m; ++k) {
    const double end = arcs[k].lo + arcs[k].len;
    for (std::size_t q = 1; q < m; ++q) {  // the arcs starting within this one, cyclically
      const std::size_t r = k + q;
      const Arc& b = arcs[r < m ? r : r - m];
      if ((r < m ? b.lo : b.lo + C) >= end) break;
      const std::uint32_t x = std::min(arcs[k].probe, b.probe),
                          y = std::max(arcs[k].probe, b.probe);
      pairs.push_back(std::uint64_t{x} << 32 | y);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const std::uint64_t xy : pairs) check_pair(probes[xy >> 32], probes[xy & 0xffffffffu]);
  return out;
}

}  // namespace ecosim
