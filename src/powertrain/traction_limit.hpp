#pragma once
// The traction limit (spec section 8): a vehicle's speed over a step is the commanded speed limited
// to what its powertrain can deliver, as FASTSim's achieved speed and ADVISOR's backward-forward
// check do. Upwards the motor envelope at the step's mean speed, through the driveline, minus the
// road load:  M (v1 - v0) / dt <= T_mgMax(w(V)) g eta_gear / r - F(V),  V = (v0 + v1) / 2;
// downwards the friction brakes:  -(M (v1 - v0) / dt + F(V)) <= T_brkMax / r.
// Both sides are monotone in v1, and on each cell of the envelope table (linear in rpm, so in V)
// the boundary is a quadratic in V: the limit is solved in closed form, not by search. A speed the
// limit returns never saturates bev_step's (1.5) or (1.6): it is checked with bev_step's own
// arithmetic (step_motion.hpp) and moved inside by rounding steps if it has to be.
#include <cstdint>
#include <vector>

#include "powertrain/bev_params.hpp"
#include "powertrain/step_motion.hpp"

namespace ecosim {

// What the limit did over an episode (or any run of steps).
struct LimitCounts {
  std::int64_t steps = 0;  // steps whose command was cut
  double cut_mps = 0;      // the sum of |commanded - reached| over those steps
  LimitCounts& operator+=(const LimitCounts& o) {
    steps += o.steps;
    cut_mps += o.cut_mps;
    return *this;
  }
};

class TractionLimit {
 public:
  TractionLimit() = default;
  explicit TractionLimit(const BevParams& p);

  // The speed at the end of a step of dt seconds from v0 (m/s, >= 0), the commanded speed `v1`
  // where the powertrain can deliver it, else the nearest speed it can. Counts a cut in `counts`.
  double limit(double v0, double v1, double dt, LimitCounts& counts) const;
  // Whether the motor (motoring demand) and the brakes can deliver v0 -> v1 over dt.
  bool motor_can(double v0, double v1, double dt) const;
  bool brakes_can(double v0, double v1, double dt) const;

 private:
  bool motor_allows(const StepMotion& m) const;  // a motoring demand within the envelope
  double motor_bound(double v0, double v1, double dt) const;  // v1 beyond the motor's reach
  double brake_bound(double v0, double dt) const;             // the least speed the brakes reach

  BevParams p_;
  double rpm_per_mps_ = 0;            // MG rpm per m/s of vehicle speed, g / r * 30 / pi
  double torque_to_n_ = 0;            // MG torque to force at the wheels, g eta_gear / r
  std::vector<double> x_rpm_, y_nm_;  // the envelope T_mgMax(rpm)
  // The envelope's least value: a demand at or below it is within the envelope at any speed, so
  // most steps (cruising, slowing) need no lookup.
  double floor_nm_ = 0;
};

}  // namespace ecosim
