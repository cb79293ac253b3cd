#pragma once
// The closed multi-lane ring the co-simulation runs on, and arithmetic on ring coordinates.
// A ring coordinate s in [0, circumference) is the position of a vehicle's front bumper along the
// ring, the same on every lane (all lanes of an edge have the same length).
#include <string>
#include <vector>

namespace ecosim {

struct RingRoad {
  double circumference_m = 0;
  int lanes = 0;                      // lane 0 is the right-most
  double lane_width_m = 3.6;          // every lane's [FSM17]; SUMO's network gives it
  std::vector<std::string> edges;     // in driving order
  std::vector<double> edge_offset_m;  // ring coordinate of each edge's start
  std::vector<double> edge_length_m;

  // Index of the edge holding ring coordinate s, and s's position on it.
  std::pair<std::size_t, double> locate(double s) const;
};

// s modulo c, for s outside [0, c).
double wrap_ring_outside(double s, double c);
// s modulo c, in [0, c). Inline: it is on the per-pair paths of the neighbour scan and the
// collision check, and nearly every value is already within [0, c).
inline double wrap_ring(double s, double c) {
  if (s >= 0 && s < c) return s;
  if (s < 0 && s >= -c) {  // one lap below, as wrap_ring_outside computes it (issue 31)
    s += c;
    return s >= c ? 0.0 : s;
  }
  return wrap_ring_outside(s, c);
}
// The shortest signed distance from a to b along the ring, in (-c/2, c/2].
inline double ring_delta(double a, double b, double c) {
  double d = wrap_ring(b - a, c);
  if (d > 0.5 * c) d -= c;
  return d;
}

}  // namespace ecosim
