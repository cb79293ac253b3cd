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
  std::vector<std::string> edges;     // in driving order
  std::vector<double> edge_offset_m;  // ring coordinate of each edge's start
  std::vector<double> edge_length_m;

  // Index of the edge holding ring coordinate s, and s's position on it.
  std::pair<std::size_t, double> locate(double s) const;
};

// s modulo c, in [0, c).
double wrap_ring(double s, double c);
// The shortest signed distance from a to b along the ring, in (-c/2, c/2].
double ring_delta(double a, double b, double c);

}  // namespace ecosim
