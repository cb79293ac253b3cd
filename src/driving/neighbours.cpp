#include "driving/neighbours.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <span>

namespace ecosim {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// The nearest car in each slot: its centre-to-centre distance ahead (>= 0) or behind (> 0), kNone
// when there is none, and its index.
struct Slots {
  std::array<double, kNeighbourCount> best;
  std::array<int, kNeighbourCount> who{};
  Slots() { best.fill(kNone); }
};

std::size_t slot_index(Neighbour k) { return static_cast<std::size_t>(k); }

// Turns the nearest cars into gaps and rates; shared by both scans so that their arithmetic is the
// same.
void fill_scan(const Slots& slots, const std::vector<VehicleState>& states, const VehicleState& me,
               double L, double horizon_m, NeighbourScan& out) {
  for (int k = 0; k < kNeighbourCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (slots.best[i] == kNone) continue;
    const double gap = slots.best[i] - L;
    if (gap > horizon_m) continue;
    const VehicleState& o = states[static_cast<std::size_t>(slots.who[i])];
    const bool is_rear =
        k == static_cast<int>(Neighbour::RearLeft) || k == static_cast<int>(Neighbour::RearRight);
    out.n[i] = {true, gap, is_rear ? me.speed - o.speed : o.speed - me.speed};
  }
}

// Keeps (d, j) if it is nearer than the slot's car, or as near with a lower index (the reference
// scan visits vehicles in index order and keeps the first of equal distances).
void keep_nearest(double& best, int& who, double d, int j) {
  if (d < best || (d == best && j < who)) {
    best = d;
    who = j;
  }
}

// A vehicle in one lane its footprint overlaps, with its ring position beside it so that sorting
// and scanning read no state.
struct Entry {
  int lane, vehicle;
  double s;
};

bool entry_before(const Entry& a, const Entry& b) {
  if (a.lane != b.lane) return a.lane < b.lane;
  if (a.s != b.s) return a.s < b.s;
  return a.vehicle < b.vehicle;
}

struct LaneNearest {
  double ahead = kNone;  // as in scan_neighbours: wrap_ring(o.s - me.s), in [0, C)
  int front = -1;
  double behind = kNone;  // C - ahead, for ahead > 0
  int rear = -1;
};

// The nearest vehicles ahead and behind `self` in one lane. `lane` holds the lane's active vehicles
// sorted by ring position. Walking the lane cyclically from the first vehicle at or after me.s,
// ahead = wrap_ring(o.s - me.s) does not decrease, except that a vehicle a rounding error behind
// me.s can wrap to exactly 0 at the very end. So the nearest in front is the first entry (with
// the entries equal to it), or one of those wrapped to 0 at the end; the nearest behind is the
// last entry with ahead > 0 (with the entries before it that give the same C - ahead).
// `p` is the index of the first entry at or after me_s (a lower bound; LaneCursor keeps it).
LaneNearest nearest_in_lane(std::span<const Entry> lane, int self, double me_s, double C,
                            std::size_t p) {
  LaneNearest r;
  const std::size_t n = lane.size();
  if (n == 0) return r;
  // The usual case in four distances (issue 31): the two entries from p on (past `self` when it
  // is the entry at p) and the two before p, none of them `self`, with no tie and nothing behind
  // at distance 0. Then the loops below would stop after exactly these, with the first entry in
  // front and the last behind.
  if (n >= 4) {
    std::size_t f = p < n ? p : p - n;
    const std::size_t l = f > 0 ? f - 1 : n - 1, m = l > 0 ? l - 1 : n - 1;
    // In its own lane the vehicle is usually the entry at p: the loops skip it, and so does this.
    if (lane[f].vehicle == self && n >= 5) f = f + 1 < n ? f + 1 : 0;
    const std::size_t g = f + 1 < n ? f + 1 : 0;
    const int jf = lane[f].vehicle, jg = lane[g].vehicle, jl = lane[l].vehicle,
              jm = lane[m].vehicle;
    if (jf != self && jg != self && jl != self && jm != self) {
      const auto ahead_of = [&](std::size_t k) { return wrap_ring(lane[k].s - me_s, C); };
      const double df = ahead_of(f), dg = ahead_of(g), dl = ahead_of(l), dm = ahead_of(m);
      if (dg != df && dl != 0 && dm != 0 && C - dm != C - dl) {
        return {df, jf, C - dl, jl};
      }
    }
  }
  const auto cyclic = [&](std::size_t k) -> const Entry& {  // k < n: one subtraction wraps it
    const std::size_t q = p + k;
    return lane[q < n ? q : q - n];
  };
  const auto ahead_of = [&](const Entry& e) { return wrap_ring(e.s - me_s, C); };
  // In front: the run of entries equal to the first, from the start.
  for (std::size_t k = 0; k < n; ++k) {
    const Entry& e = cyclic(k);
    const int j = e.vehicle;
    if (j == self) continue;
    const double d = ahead_of(e);
    if (r.front >= 0 && d != r.ahead) break;
    keep_nearest(r.ahead, r.front, d, j);
  }
  // ... or an entry that wrapped to 0, from the end.
  for (std::size_t k = n; k-- > 0;) {
    const Entry& e = cyclic(k);
    const int j = e.vehicle;
    if (j == self) continue;
    const double d = ahead_of(e);
    if (d != 0) break;
    keep_nearest(r.ahead, r.front, d, j);
  }
  // Behind: from the end, past the entries at ahead 0 (which are never behind).
  for (std::size_t k = n; k-- > 0;) {
    const Entry& e = cyclic(k);
    const int j = e.vehicle;
    if (j == self) continue;
    const double d = ahead_of(e);
    if (d == 0) {
      if (r.rear >= 0) break;
      continue;
    }
    const double b = C - d;
    if (r.rear >= 0 && b != r.behind) break;
    keep_nearest(r.behind, r.rear, b, j);
  }
  return r;
}

// The first entry of a lane at or after a position, for positions visited in increasing order (the
// vehicles of a lane, in their sorted order): the lower bound moves forward only, so a whole lane's
// bounds cost one pass instead of a binary search each (issue 31).
struct LaneCursor {
  std::span<const Entry> lane;
  std::size_t p = 0;
  std::size_t at_or_after(double s) {
    while (p < lane.size() && lane[p].s < s) ++p;
    return p;
  }
};

// Sorts by entry_before, fast when the entries are nearly in order: the loop scans every step and
// the vehicles' order changes little from one step to the next (issue 31). Any correct sort gives
// the same order, since no two entries compare equal.
void insertion_sort(std::vector<Entry>& v) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!entry_before(v[i], v[i - 1])) continue;
    const Entry e = v[i];
    std::size_t k = i;
    do {
      v[k] = v[k - 1];
      --k;
    } while (k > 0 && entry_before(e, v[k - 1]));
    v[k] = e;
  }
}

// Lists the active vehicles in every lane their footprint overlaps, in the last call's order (the
// entries still valid first, then the new ones), so that the sort has little to do (issue 31).
// `listed` is scratch: per vehicle, 1 its own lane listed, 2 the other lane. False if some
// position is off the ring [0, C) (or NaN).
bool list_entries(const std::vector<VehicleState>& states, const std::vector<char>& active,
                  double C, std::vector<Entry>& entries, std::vector<unsigned char>& listed) {
  listed.assign(states.size(), 0);
  std::size_t kept = 0;
  for (const Entry& e : entries) {
    const auto j = static_cast<std::size_t>(e.vehicle);
    if (j >= states.size() || !active[j]) continue;
    const VehicleState& v = states[j];
    const unsigned char bit = e.lane == v.lane                              ? 1
                              : changing_lane(v) && e.lane == other_lane(v) ? 2
                                                                            : 0;
    if (bit == 0 || (listed[j] & bit) != 0) continue;
    listed[j] |= bit;
    entries[kept++] = {e.lane, e.vehicle, v.s};
  }
  entries.resize(kept);
  bool on_ring = true;
  for (std::size_t j = 0; j < states.size(); ++j) {
    if (!active[j]) continue;
    const VehicleState& v = states[j];
    if ((listed[j] & 1) == 0) entries.push_back({v.lane, static_cast<int>(j), v.s});
    if (changing_lane(v) && (listed[j] & 2) == 0) {
      entries.push_back({other_lane(v), static_cast<int>(j), v.s});
    }
    on_ring = on_ring && v.s >= 0 && v.s < C;  // false for NaN too
  }
  return on_ring;
}

// Each lane's run in the sorted entries; few lanes, so a linear list.
class LaneRuns {
 public:
  void index(const std::vector<Entry>& entries) {
    runs_.clear();
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const int lane = entries[k].lane;
      if (runs_.empty() || runs_.back().lane != lane) runs_.push_back({lane, k, k});
      runs_.back().end = k + 1;
    }
  }
  std::span<const Entry> lane(const std::vector<Entry>& entries, int lane) const {
    for (const Run& r : runs_) {
      if (r.lane == lane) return {entries.data() + r.begin, r.end - r.begin};
    }
    return {};
  }

 private:
  struct Run {
    int lane;
    std::size_t begin, end;
  };
  std::vector<Run> runs_;
};

// Vehicle i's scan from the cursors into its lane and the two beside it (lane - 1, lane, lane + 1).
void scan_from_cursors(const std::vector<VehicleState>& states, int i, double C, double L,
                       double horizon_m, std::array<LaneCursor, 3>& cursor, NeighbourScan& scan) {
  const VehicleState& me = states[static_cast<std::size_t>(i)];
  Slots slots;
  LaneCursor& own_cursor = cursor[1];
  const LaneNearest own =
      nearest_in_lane(own_cursor.lane, i, me.s, C, own_cursor.at_or_after(me.s));
  if (own.ahead < L || own.behind < L) scan.own_overlap = true;
  slots.best[slot_index(Neighbour::Front)] = own.ahead;
  slots.who[slot_index(Neighbour::Front)] = own.front;
  for (const int side : {+1, -1}) {
    LaneCursor& c = cursor[static_cast<std::size_t>(side + 1)];
    const LaneNearest n = nearest_in_lane(c.lane, i, me.s, C, c.at_or_after(me.s));
    // Some car of the lane overlaps exactly when the nearest ahead or behind does.
    if (n.ahead < L || n.behind < L) (side > 0 ? scan.left_overlap : scan.right_overlap) = true;
    const Neighbour front = side > 0 ? Neighbour::FrontLeft : Neighbour::FrontRight;
    const Neighbour rear = side > 0 ? Neighbour::RearLeft : Neighbour::RearRight;
    slots.best[slot_index(front)] = n.ahead;
    slots.who[slot_index(front)] = n.front;
    slots.best[slot_index(rear)] = n.behind;
    slots.who[slot_index(rear)] = n.rear;
  }
  fill_scan(slots, states, me, L, horizon_m, scan);
}

}  // namespace

NeighbourScan scan_neighbours(const std::vector<VehicleState>& states,
                              const std::vector<char>& active, int self, const RingRoad& road,
                              double L, double horizon_m) {
  const double C = road.circumference_m;
  const VehicleState& me = states[static_cast<std::size_t>(self)];
  Slots slots;
  NeighbourScan out;
  for (std::size_t j = 0; j < states.size(); ++j) {
    if (!active[j] || static_cast<int>(j) == self) continue;
    const VehicleState& o = states[j];
    // Equal lengths: front-to-front distance equals centre-to-centre distance.
    const double ahead = wrap_ring(o.s - me.s, C);  // [0, C)
    const double behind = ahead > 0 ? C - ahead : kNone;
    auto consider = [&](Neighbour slot, double d) {
      const auto k = slot_index(slot);
      if (d < slots.best[k]) {
        slots.best[k] = d;
        slots.who[k] = static_cast<int>(j);
      }
    };
    // Every lane o's footprint overlaps: its own, and while changing lane the one it came from.
    const int lanes_of_o[2] = {o.lane, other_lane(o)};
    for (int k = 0; k < (changing_lane(o) ? 2 : 1); ++k) {
      const int lane = lanes_of_o[k];
      const int side = lane - me.lane;  // +1 left, -1 right
      if (side < -1 || side > 1) continue;
      const bool overlap = ahead < L || behind < L;
      if (side == 0) {
        if (overlap) out.own_overlap = true;
        consider(Neighbour::Front, ahead);
      } else {
        if (overlap) (side > 0 ? out.left_overlap : out.right_overlap) = true;
        consider(side > 0 ? Neighbour::FrontLeft : Neighbour::FrontRight, ahead);
        consider(side > 0 ? Neighbour::RearLeft : Neighbour::RearRight, behind);
      }
    }
  }
  fill_scan(slots, states, me, L, horizon_m, out);
  return out;
}

void scan_all_neighbours(const std::vector<VehicleState>& states, const std::vector<char>& active,
                         const RingRoad& road, double L, double horizon_m,
                         std::vector<NeighbourScan>& out) {
  const double C = road.circumference_m;
  out.assign(states.size(), NeighbourScan{});
  // Scratch of every call, kept between calls: the loop scans every step (issue 31).
  thread_local std::vector<Entry> entries;
  thread_local std::vector<unsigned char> listed;
  if (!list_entries(states, active, C, entries, listed)) {
    // The cyclic order of nearest_in_lane holds only for positions in [0, C).
    for (const Entry& e : entries) {
      if (e.lane != states[static_cast<std::size_t>(e.vehicle)].lane) continue;
      out[static_cast<std::size_t>(e.vehicle)] =
          scan_neighbours(states, active, e.vehicle, road, L, horizon_m);
    }
    entries.clear();  // unsorted: the next call starts afresh
    return;
  }
  insertion_sort(entries);
  thread_local LaneRuns runs;
  runs.index(entries);
  // Cursors into the scanning vehicle's lane and its two neighbours, renewed with each lane.
  int cursor_lane = 0;
  std::array<LaneCursor, 3> cursor;  // lane - 1, lane, lane + 1
  bool have_cursors = false;
  for (const Entry& e : entries) {
    const int i = e.vehicle;
    const VehicleState& me = states[static_cast<std::size_t>(i)];
    if (e.lane != me.lane) continue;  // each vehicle scans once, from its own lane
    if (!have_cursors || cursor_lane != me.lane) {
      for (int d = -1; d <= 1; ++d)
        cursor[static_cast<std::size_t>(d + 1)] = {runs.lane(entries, me.lane + d)};
      cursor_lane = me.lane;
      have_cursors = true;
    }
    scan_from_cursors(states, i, C, L, horizon_m, cursor, out[static_cast<std::size_t>(i)]);
  }
}

}  // namespace ecosim
