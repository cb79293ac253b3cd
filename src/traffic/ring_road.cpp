#include "traffic/ring_road.hpp"

#include <cmath>

namespace ecosim {

double wrap_ring_outside(double s, double c) {
  // Most of the rest is within one more lap: avoid fmod there.
  if (s < 0 && s >= -c) {
    s += c;
    return s >= c ? 0.0 : s;
  }
  if (s >= c && s < 2 * c) return s - c;
  double r = std::fmod(s, c);
  if (r < 0) r += c;
  return r >= c ? 0.0 : r;  // fmod of a value just below 0 can round to c
}

std::pair<std::size_t, double> RingRoad::locate(double s) const {
  const double w = wrap_ring(s, circumference_m);
  for (std::size_t e = edges.size(); e-- > 0;) {
    if (w >= edge_offset_m[e]) return {e, w - edge_offset_m[e]};
  }
  return {0, w};
}

}  // namespace ecosim
