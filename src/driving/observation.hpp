#pragma once
// Discrete observations (paper section 1.4.2, spec section 3): 11 for level-k drivers (range and
// range rate of the five neighbours, own lane), 13 for the AV (plus its speed and battery SOC),
// each in three categories, encoded as a base-3 number.
#include <array>
#include <cstdint>

#include "driving/neighbours.hpp"

namespace ecosim {

struct ObservationParams {
  double close_m = 20;              // [chosen] close < 20 m <= nominal < 40 m <= far
  double nominal_m = 40;            // [chosen]
  double rate_mps = 0.5;            // [chosen] approaching < -0.5 <= stable <= +0.5 < moving away
  double horizon_m = 100;           // [chosen] no vehicle within 100 m: far, stable
  double av_speed_low_mps = 17.22;  // [paper] low <= 17.22 < medium <= 22.22 < high
  double av_speed_medium_mps = 22.22;  // [paper]
  double av_soc_low_pct = 70;          // [paper] low < 70 <= medium < 80 <= high
  double av_soc_medium_pct = 80;       // [paper]
};

enum class RangeCat : std::uint8_t { Close = 0, Nominal = 1, Far = 2 };
enum class RateCat : std::uint8_t { Approaching = 0, Stable = 1, MovingAway = 2 };
enum class LaneCat : std::uint8_t { Right = 0, Middle = 1, Left = 2 };

inline constexpr int kLevelKObservations = 11;
inline constexpr int kAvObservations = 13;
inline constexpr std::uint32_t kLevelKStates = 177147;  // 3^11
inline constexpr std::uint32_t kAvStates = 1594323;     // 3^13

// Value order: for each neighbour in Neighbour order (front, front-left, front-right, rear-left,
// rear-right) its range then its rate, then the lane, then (AV only) speed and SOC. The index is
// sum value[i] * 3^i, so a level-k index equals the AV index with speed and SOC at 0.
struct Observation {
  std::array<std::uint8_t, kAvObservations> values{};
  int count = kLevelKObservations;

  RangeCat range(Neighbour n) const {
    return static_cast<RangeCat>(values[2 * static_cast<int>(n)]);
  }
  RateCat rate(Neighbour n) const {
    return static_cast<RateCat>(values[2 * static_cast<int>(n) + 1]);
  }
  LaneCat lane() const { return static_cast<LaneCat>(values[10]); }
  std::uint32_t index() const;
};

RangeCat range_category(double gap_m, const ObservationParams& p);
RateCat rate_category(double rate_mps, const ObservationParams& p);

// The 11 level-k observations of a vehicle in `lane` of a road with `lanes` lanes.
Observation observe_level_k(const NeighbourScan& scan, int lane, int lanes,
                            const ObservationParams& p);
// The 13 AV observations.
Observation observe_av(const NeighbourScan& scan, int lane, int lanes, double speed_mps,
                       double soc_pct, const ObservationParams& p);

}  // namespace ecosim
