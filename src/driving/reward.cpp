#include "driving/reward.hpp"

#include <algorithm>
#include <cmath>

#include "util/mpge.hpp"

namespace ecosim {
namespace {

double effort(Action a) {  // (1.23)
  switch (a) {
    case Action::Maintain:
      return 0;
    case Action::Accelerate:
    case Action::Decelerate:
      return -1;
    case Action::MoveLeft:
    case Action::MoveRight:
      return -3;
    case Action::HardAccelerate:
    case Action::HardDecelerate:
      return -5;
  }
  return 0;
}

}  // namespace

double energy_rate_feature(const EnergyRate& in, const RewardParams& p) {
  const double E = in.energy_j;
  if (std::abs(E) < p.energy_floor_j) return 0.0;
  const double e =
      (in.mean_speed_mps * E - in.distance_m * in.battery_power_w) / (E * E) * kMpgeGamma;
  return std::clamp(e, -p.energy_rate_clip, p.energy_rate_clip);  // (1.24), bounded
}

RewardComponents compute_reward(bool ego_collided, double speed_mps, RangeCat front_range,
                                Action action, const EnergyRate& energy, const RewardParams& p) {
  RewardComponents r;
  r.c = ego_collided ? -1.0 : 0.0;                                 // (1.20)
  r.v = (speed_mps - p.nominal_speed_mps) / p.nominal_accel_mps2;  // (1.21)
  r.h = front_range == RangeCat::Far ? 1.0
                                     : (front_range == RangeCat::Nominal ? 0.0 : -1.0);  // (1.22)
  r.u = effort(action);
  r.e = energy_rate_feature(energy, p);
  r.r1 = p.w1 * r.c + p.w2 * r.v + p.w3 * r.h + p.w4 * r.u;  // (1.18)
  r.r2 = p.w5 * r.e;                                         // (1.19)
  r.total = r.r1 + r.r2;                                     // (1.17)
  return r;
}

}  // namespace ecosim
