#pragma once
// The motion of one backward-model step, v0 -> v1 over dt (paper eqs 1.1-1.4, spec section 8):
// the mean speed, the acceleration, the MG speed and the torque the wheels need. One definition,
// used by bev_step and by the traction limit (traction_limit.hpp), so that a speed the limit
// allows never saturates the motor in bev_step by a rounding difference.
#include <numbers>

#include "powertrain/bev_params.hpp"

namespace ecosim {

inline constexpr double kRadPerSecToRpm = 30.0 / std::numbers::pi;

struct StepMotion {
  double mean_speed_mps;   // V = (v0 + v1) / 2 [chosen; SUMO's ballistic update]
  double accel_mps2;       // dV/dt = (v1 - v0) / dt
  double mg_speed_radps;   // w = V g / r (1.1)
  double mg_speed_rpm;     // w in rpm, the axis of the motor maps
  double wheel_torque_nm;  // T_whl = T_a + T_l (1.2)-(1.4)
};

// The road-load force F(V) = a + b V + c V^2 (EPA coast-down forces); 0 at rest [chosen: a car at
// rest has no rolling resistance].
inline double road_load_n(const BevParams& p, double V) {
  return V > 0 ? p.road_load_a_n + p.road_load_b_n_per_mps * V + p.road_load_c_n_per_mps2 * V * V
               : 0.0;
}

inline StepMotion step_motion(const BevParams& p, double v0, double v1, double dt) {
  const double g = p.final_drive_ratio;
  const double r = p.wheel_radius_m;
  const double V = 0.5 * (v0 + v1);
  const double accel = (v1 - v0) / dt;
  const double w = V * g / r;                // (1.1)
  const double T_a = accel * p.mass_kg * r;  // (1.2)
  const double T_l = r * road_load_n(p, V);  // (1.3) with forces, hence r
  return {V, accel, w, w * kRadPerSecToRpm, T_a + T_l};
}

// The least battery energy a step can draw: the work the wheels do, the change of kinetic energy
// plus the road-load work, 1/2 M (v1^2 - v0^2) + F(V) V dt. Every efficiency on the way is at most
// 1, so a battery that draws less than this (or regenerates more than minus this) has made energy.
inline double wheel_work_j(const BevParams& p, double v0, double v1, double dt) {
  const double V = 0.5 * (v0 + v1);
  return 0.5 * p.mass_kg * (v1 * v1 - v0 * v0) + road_load_n(p, V) * V * dt;
}

// The energy balance of one step (spec section 8's invariant): the battery's energy over the step
// is at least the wheels' work, within rounding (a relative 1e-9 and 1 mJ).
inline bool energy_balance_holds(double battery_energy_j, double wheel_work_j) {
  const double scale = (battery_energy_j < 0 ? -battery_energy_j : battery_energy_j) +
                       (wheel_work_j < 0 ? -wheel_work_j : wheel_work_j);
  return battery_energy_j >= wheel_work_j - (1e-9 * scale + 1e-3);
}

}  // namespace ecosim
