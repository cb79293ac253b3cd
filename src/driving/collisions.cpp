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

// The active vehicles' lane bits and ring positions side by side: what the quick tests read.
struct Probe {
  std::uint64_t bits;
  double s_before, s_after;
  int index;
};

// Checks one pair by the spec's rule (the header's), appending its collision to `out`.
class PairCheck {
 public:
  PairCheck(const std::vector<VehicleState>& before, const std::vector<VehicleState>& after,
            const RingRoad& road, double L, double w, std::vector<Collision>& out)
      : before_(before),
        after_(after),
        C_(road.circumference_m),
        W_(road.lane_width_m),
        L_(L),
        w_(w),
        out_(out) {}

  void operator()(const Probe& P, const Probe& Q) const {
    // A quick test first: footprints that overlap laterally overlap a common lane, and pairs
    // that never shared a lane during the step are most pairs.
    if ((P.bits & Q.bits) == 0) return;
    const double ds_before = ring_delta(P.s_before, Q.s_before, C_);
    const double ds_after = ring_delta(P.s_after, Q.s_after, C_);
    // Apart by a length or more at both ends, in the same order: no overlap at the end, none
    // midway (the mean of two distances beyond L on one side is beyond L) and no pass. Most
    // pairs that shared a lane end here, before the lateral arithmetic.
    if (std::abs(ds_before) >= L_ && std::abs(ds_after) >= L_ &&
        (ds_before > 0) == (ds_after > 0)) {
      return;
    }
    full_check(P.index, Q.index, ds_before, ds_after);
  }

 private:
  void full_check(int i, int j, double ds_before, double ds_after) const {
    const VehicleState& bi = before_[static_cast<std::size_t>(i)];
    const VehicleState& ai = after_[static_cast<std::size_t>(i)];
    const VehicleState& bj = before_[static_cast<std::size_t>(j)];
    const VehicleState& aj = after_[static_cast<std::size_t>(j)];
    const double dy_before = lateral_position_m(bj, W_) - lateral_position_m(bi, W_);
    const double dy_after = lateral_position_m(aj, W_) - lateral_position_m(ai, W_);
    // Speeds are far below C / 4 per step, so the shortest signed distances tell the order.
    const bool near = std::abs(ds_before) < 0.25 * C_ && std::abs(ds_after) < 0.25 * C_;
    const bool at_end = std::abs(ds_after) < L_ && std::abs(dy_after) < w_;
    // Pass-through: side by side laterally at the start and at the end, no overlap at the end,
    // and the order reversed.
    if (!at_end && near && std::abs(dy_before) < w_ && std::abs(dy_after) < w_ &&
        (ds_before > 0) != (ds_after > 0)) {
      out_.push_back({i, j, CollisionKind::PassThrough, shared_lane(bi, ai, bj, aj)});
      return;
    }
    const bool at_middle = near && std::abs(0.5 * (ds_before + ds_after)) < L_ &&
                           std::abs(0.5 * (dy_before + dy_after)) < w_;
    if (!at_end && !at_middle) return;
    const bool moved_i = lateral_position_m(ai, W_) != lateral_position_m(bi, W_);
    const bool moved_j = lateral_position_m(aj, W_) != lateral_position_m(bj, W_);
    CollisionKind kind = CollisionKind::RearEnd;
    if (moved_i && moved_j && dy_before * dy_after < 0) {
      kind = CollisionKind::LaneSwap;
    } else if (moved_i || moved_j) {
      kind = CollisionKind::Merge;
    }
    out_.push_back({i, j, kind, shared_lane(bi, ai, bj, aj)});
  }

  const std::vector<VehicleState>& before_;
  const std::vector<VehicleState>& after_;
  double C_, W_, L_, w_;
  std::vector<Collision>& out_;
};

// Each vehicle's path over the step, widened by L / 2 (and a millimetre for rounding) at both
// ends: an arc of the ring.
struct Arc {
  double lo, len;
  std::uint32_t probe;
};

// Fills the arcs of the probes, keeping the order of the last call's arcs (nearly this call's:
// cars seldom pass one another, so the insertion sort that follows has little to do). False if
// the sweep cannot be used: positions off the ring (or NaN), or an arc of a quarter ring or more.
bool fill_arcs(const std::vector<Probe>& probes, double C, double L, std::vector<Arc>& arcs) {
  const std::size_t m = probes.size();
  if (arcs.size() != m) {
    arcs.resize(m);
    for (std::size_t k = 0; k < m; ++k) arcs[k].probe = static_cast<std::uint32_t>(k);
  }
  const double margin = 0.5 * L + 1e-3;
  if (!(C > 0 && L >= 0)) return false;
  for (std::size_t k = 0; k < m; ++k) {
    const Probe& P = probes[arcs[k].probe];
    if (!(P.s_before >= 0 && P.s_before < C && P.s_after >= 0 && P.s_after < C)) return false;
    const double d = ring_delta(P.s_before, P.s_after, C);
    arcs[k].len = std::abs(d) + 2 * margin;
    if (!(arcs[k].len < 0.25 * C)) return false;
    arcs[k].lo = wrap_ring(P.s_before + std::min(0.0, d) - margin, C);
  }
  for (std::size_t k = 1; k < m; ++k) {
    const Arc a = arcs[k];
    std::size_t q = k;
    for (; q > 0 && arcs[q - 1].lo > a.lo; --q) arcs[q] = arcs[q - 1];
    arcs[q] = a;
  }
  return true;
}

// The pairs of probes whose arcs (sorted by their start) meet, each once, in the order of the
// full loop over pairs: (x, y) as x << 32 | y with x < y, sorted.
void meeting_pairs(const std::vector<Arc>& arcs, double C, std::vector<std::uint64_t>& pairs) {
  const std::size_t m = arcs.size();
  pairs.clear();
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
}

}  // namespace

std::vector<Collision> detect_collisions(const std::vector<VehicleState>& before,
                                         const std::vector<VehicleState>& after,
                                         const std::vector<char>& active, const RingRoad& road,
                                         double L, double w) {
  const double C = road.circumference_m;
  std::vector<Collision> out;
  // Scratch kept between calls: the loop checks every step (issue 31).
  thread_local std::vector<Probe> probes;
  probes.clear();
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (!active[i]) continue;
    probes.push_back(
        {lane_bits(before[i]) | lane_bits(after[i]), before[i].s, after[i].s, static_cast<int>(i)});
  }
  const PairCheck check_pair(before, after, road, L, w, out);
  // Only pairs whose paths over the step come within a car length can collide: any other pair is
  // apart by L or more at both ends in the same order, or (nearly opposite on the ring) not near
  // at all, and check_pair adds nothing for it. A sweep over the arcs finds the pairs of arcs that
  // meet, about one per vehicle instead of m (m - 1) / 2 pairs (issue 31). They are checked in
  // the order of the full loop, so the output is the same.
  thread_local std::vector<Arc> arcs;
  thread_local std::vector<std::uint64_t> pairs;
  if (!fill_arcs(probes, C, L, arcs)) {
    for (std::size_t pi = 0; pi < probes.size(); ++pi) {
      for (std::size_t pj = pi + 1; pj < probes.size(); ++pj) check_pair(probes[pi], probes[pj]);
    }
    return out;
  }
  meeting_pairs(arcs, C, pairs);
  for (const std::uint64_t xy : pairs) check_pair(probes[xy >> 32], probes[xy & 0xffffffffu]);
  return out;
}

}  // namespace ecosim
