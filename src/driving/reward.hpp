#pragma once
// The ego's reward (paper eqs 1.17-1.24, spec section 5): R = R1 + R2,
// R1 = w1 c + w2 v + w3 h + w4 u, R2 = w5 e.
#include <array>
#include <string_view>

#include "driving/actions.hpp"
#include "driving/observation.hpp"

namespace ecosim {

struct RewardParams {
  double w1 = 10000, w2 = 5, w3 = 1, w4 = 1, w5 = 5;  // [paper]
  double nominal_speed_mps = 22.22;                   // v_n [chosen]
  double nominal_accel_mps2 = 2.5;                    // a_n [chosen]
  // e = dMPGe/dt (1.24) is singular while E_batt is near 0 and flips sign with net regeneration:
  // e = 0 while |E_batt| < energy_floor_j, and e is clipped to +-energy_rate_clip [chosen].
  double energy_floor_j = 1.0e5;   // about 28 Wh, some 10 s of cruising
  double energy_rate_clip = 50.0;  // MPGe per second
};

struct RewardComponents {
  double c = 0, v = 0, h = 0, u = 0, e = 0;  // the five named features
  double r1 = 0, r2 = 0, total = 0;          // R1, R2 (w5 e) and R
  static constexpr std::array<std::string_view, 8> kNames = {"c", "v",  "h",  "u",
                                                             "e", "r1", "r2", "r"};
  std::array<double, 8> values() const { return {c, v, h, u, e, r1, r2, total}; }
  RewardComponents& operator+=(const RewardComponents& o) {
    c += o.c, v += o.v, h += o.h, u += o.u, e += o.e, r1 += o.r1, r2 += o.r2, total += o.total;
    return *this;
  }
};

// Energy inputs of e: the ego's distance x and E_batt since the episode start (after this step),
// its mean speed over the step and P_batt during it.
struct EnergyRate {
  double distance_m = 0, energy_j = 0, mean_speed_mps = 0, battery_power_w = 0;
};

double energy_rate_feature(const EnergyRate& in, const RewardParams& p);

RewardComponents compute_reward(bool ego_collided, double speed_mps, RangeCat front_range,
                                Action action, const EnergyRate& energy, const RewardParams& p);

}  // namespace ecosim
