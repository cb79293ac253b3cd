#include "traffic/ring_road.hpp"

#include <cmath>

namespace ecosim {

double wrap_ring(double s, double c) {
  // Nearly every call is within one lap of [0, c): avoid fmod there (it is on the per-pair path).
  if (s >= 0 && s < c) return s;
  if (s < 0 && s >= -c) {
    s += c;
    return s >= c ? 0.0 : s;
  }
  if (s >= c && s < 2 * c) return s - c;
  double r = std::fmod(s, c);
  if (r < 0) r += c;
  return r >= c ? 0.0 : r;  // fmod of a value just below 0 can round to c
}

double ring_delta(double a, double b, double c) {
  double d = wrap_ring(b - a, c);
  if (d > 0.5 * c) d -= c;
  return d;
}

std::pair<std::size_t, double> RingRoad::locate(double s) const {
  const double w = wrap_ring(s, circumference_m);
  for (std::size_t e = edges.size(); e-- > 0;) {
    if (w >= edge_offset_m[e]) return {e, w - edge_offset_m[e]};
  }
  return {0, w};
}

}  // namespace ecosim
