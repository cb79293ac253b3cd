#pragma once
// Backward, map-based BEV powertrain: paper (Li, Li, Kolmanovsky, Girard), eqs 1.1-1.16, with the
// choices of spec section 8. One call advances the state over one step of commanded speed.
#include <cstdint>
#include <optional>

#include "powertrain/bev_params.hpp"
#include "powertrain/diagnostics.hpp"
#include "powertrain/step_motion.hpp"
#include "util/mpge.hpp"

namespace ecosim {

struct BevState {
  double soc_pct = 90;    // state of charge, %
  double energy_j = 0;    // E_batt since the start, J (discharge positive), eq 1.15
  double distance_m = 0;  // x since the start, m
  std::int64_t step = 0;  // steps taken; names the step in error messages
};

// Signals of one step. Torques are at the MG shaft unless named "wheel".
struct BevStepSignals {
  double mean_speed_mps;   // V = (v0 + v1) / 2
  double accel_mps2;       // dV/dt = (v1 - v0) / dt
  double mg_speed_radps;   // eq 1.1
  double wheel_torque_nm;  // T_whl, eq 1.4
  double mg_torque_nm;     // T_mg, eq 1.8 (negative when regenerating)
  double
      friction_brake_torque_nm;  // friction brake torque at the wheels, >= 0 (eq 1.9's magnitude)
  double mg_power_w;             // P_mg, eq 1.10 (electric, negative when regenerating)
  double battery_current_a;      // I, eq 1.13
  double battery_power_w;        // P_batt = Ns I Voc, eq 1.15
  double soc_pct;                // SOC after the step, eq 1.14
  double energy_j;               // E_batt after the step
  double distance_m;             // x after the step
};

// Advances `state` from speed v0 to v1 (m/s, >= 0) over dt seconds (> 0). Saturations and off-map
// lookups are counted in `diag`. Throws ecosim::Error naming the step and values on a non-finite
// or negative input, or a negative discriminant in eq 1.13.
BevStepSignals bev_step(const BevParams& p, BevState& state, double v0, double v1, double dt,
                        PowertrainDiagnostics& diag);

// bev_step in its two halves, for a caller that reuses the first (MotorStepCache):
// - the motor side, eqs 1.1-1.10: the motion, the torques and the MG's electric power. It reads the
//   state only for the regeneration's SOC derate, so a step that does not brake (uses_soc false)
//   gives the same result for the same vehicle, speeds and dt at any SOC;
// - the battery side, eqs 1.11-1.15, which advances the state.
struct BevMotorStep {
  StepMotion motion;
  double mg_torque_nm;
  double friction_brake_torque_nm;
  double mg_power_w;
  bool uses_soc;  // braking: the regeneration depends on the SOC
};
BevMotorStep bev_motor_step(const BevParams& p, const BevState& state, double v0, double v1,
                            double dt, PowertrainDiagnostics& diag);
BevStepSignals bev_battery_step(const BevParams& p, BevState& state, const BevMotorStep& motor,
                                double dt, PowertrainDiagnostics& diag);

// MPGe = x / E_batt * gamma (eq 1.16); empty when E_batt <= 0 (net regeneration or no motion).
std::optional<double> mpge(double distance_m, double energy_j);

// Battery energy per distance in Wh/km; empty when the distance is 0.
std::optional<double> wh_per_km(double distance_m, double energy_j);

}  // namespace ecosim
