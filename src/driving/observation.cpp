#include "driving/observation.hpp"

namespace ecosim {

RangeCat range_category(double gap_m, const ObservationParams& p) {
  if (gap_m < p.close_m) return RangeCat::Close;
  if (gap_m < p.nominal_m) return RangeCat::Nominal;
  return RangeCat::Far;
}

RateCat rate_category(double rate_mps, const ObservationParams& p) {
  if (rate_mps < -p.rate_mps) return RateCat::Approaching;
  if (rate_mps > p.rate_mps) return RateCat::MovingAway;
  return RateCat::Stable;
}

std::uint32_t Observation::index() const {
  std::uint32_t idx = 0;
  for (int i = count; i-- > 0;) idx = idx * 3 + values[static_cast<std::size_t>(i)];
  return idx;
}

Observation observe_level_k(const NeighbourScan& scan, int lane, int lanes,
                            const ObservationParams& p) {
  Observation o;
  o.count = kLevelKObservations;
  for (int k = 0; k < kNeighbourCount; ++k) {
    const NeighbourInfo& n = scan.n[static_cast<std::size_t>(k)];
    // Absent (beyond the horizon, or no such lane): far and stable.
    const RangeCat r = n.present ? range_category(n.gap_m, p) : RangeCat::Far;
    const RateCat q = n.present ? rate_category(n.rate_mps, p) : RateCat::Stable;
    o.values[static_cast<std::size_t>(2 * k)] = static_cast<std::uint8_t>(r);
    o.values[static_cast<std::size_t>(2 * k + 1)] = static_cast<std::uint8_t>(q);
  }
  const LaneCat lc =
      lane <= 0 ? LaneCat::Right : (lane >= lanes - 1 ? LaneCat::Left : LaneCat::Middle);
  o.values[10] = static_cast<std::uint8_t>(lc);
  return o;
}

Observation observe_av(const NeighbourScan& scan, int lane, int lanes, double speed_mps,
                       double soc_pct, const ObservationParams& p) {
  Observation o = observe_level_k(scan, lane, lanes, p);
  o.count = kAvObservations;
  o.values[11] = speed_mps <= p.av_speed_low_mps ? 0 : (speed_mps <= p.av_speed_medium_mps ? 1 : 2);
  o.values[12] = soc_pct < p.av_soc_low_pct ? 0 : (soc_pct < p.av_soc_medium_pct ? 1 : 2);
  return o;
}

}  // namespace ecosim
