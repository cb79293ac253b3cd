// Backward BEV powertrain, paper eqs 1.1-1.16; choices from spec section 8 are marked [chosen].
#include "powertrain/bev_powertrain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "powertrain/step_motion.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

[[noreturn]] void fail(const BevState& s, const char* what, double a, double b, double c,
                       const char* names) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "powertrain step %lld: %s (%s = %.9g, %.9g, %.9g)",
                static_cast<long long>(s.step), what, names, a, b, c);
  throw Error(buf);
}

// Regeneration share of the braking demand: FASTSim's speed fade times a linear SOC derate
// [chosen] that removes regeneration as the battery approaches full.
double regen_factor(const BevParams& p, double speed, double soc_pct, PowertrainDiagnostics& diag) {
  const Lookup fade = p.regen_fraction(speed);
  diag.off_map_regen_fraction += fade.off_map;
  double derate = 1.0;
  if (soc_pct >= p.regen_soc_derate_end_pct) {
    derate = 0.0;
  } else if (soc_pct > p.regen_soc_derate_start_pct) {
    derate = (p.regen_soc_derate_end_pct - soc_pct) /
             (p.regen_soc_derate_end_pct - p.regen_soc_derate_start_pct);
  }
  return fade.value * derate;
}

}  // namespace

BevMotorStep bev_motor_step(const BevParams& p, const BevState& s, double v0, double v1, double dt,
                            PowertrainDiagnostics& diag) {
  if (!std::isfinite(v0) || !std::isfinite(v1) || !std::isfinite(dt) || v0 < 0 || v1 < 0 ||
      !(dt > 0)) {
    fail(s, "expected finite speeds >= 0 and a time step > 0", v0, v1, dt, "v0, v1, dt");
  }
  if (!std::isfinite(s.soc_pct)) fail(s, "SOC is not finite", s.soc_pct, 0, 0, "soc, -, -");
  ++diag.steps;
  const double g = p.final_drive_ratio;
  const double eta_gear = p.driveline_efficiency;

  // Mean speed and constant acceleration over the step [chosen; matches SUMO's ballistic update],
  // (1.1)-(1.4) with EPA forces, hence the factor r; no rolling resistance at rest [chosen].
  const StepMotion m = step_motion(p, v0, v1, dt);
  const double V = m.mean_speed_mps;
  const double w = m.mg_speed_radps;
  const double rpm = m.mg_speed_rpm;
  const double T_whl = m.wheel_torque_nm;

  // (1.5) motoring torque, saturated at T_mgMax(w).
  double T_mg_pos = 0.0;
  if (T_whl > 0) {
    const Lookup t_max = p.motor_max_torque_nm(rpm);
    diag.off_map_motor_envelope += t_max.off_map;
    T_mg_pos = T_whl / (g * eta_gear);
    if (T_mg_pos > t_max.value) {
      T_mg_pos = t_max.value;
      ++diag.motor_torque_saturated;
    }
  }
  // (1.6) braking demand at the wheels, saturated at T_brkMax.
  double T_whl_brk = 0.0;
  if (T_whl < 0) {
    T_whl_brk = -T_whl;
    if (T_whl_brk > p.brake_torque_max_nm) {
      T_whl_brk = p.brake_torque_max_nm;
      ++diag.brake_torque_saturated;
    }
  }
  // (1.7) regenerated MG torque, within T_mgRegLim(w) = min(T_max, P_max / w) [chosen], and
  // (1.9) the friction brakes taking the rest of the braking demand.
  double T_mg_reg = 0.0;
  double friction = 0.0;
  if (T_whl_brk > 0) {
    const double reg_lim =
        w > 0 ? std::min(p.regen_torque_max_nm, p.regen_power_max_w / w) : p.regen_torque_max_nm;
    double demand = T_whl_brk * eta_gear / g;
    if (demand > reg_lim) {
      demand = reg_lim;
      ++diag.regen_torque_limited;
    }
    T_mg_reg = regen_factor(p, V, s.soc_pct, diag) * demand;
    friction = std::max(0.0, T_whl_brk - T_mg_reg * g / eta_gear);
  }
  const double T_mg = T_whl > 0 ? T_mg_pos : -T_mg_reg;  // (1.8)

  // (1.10) MG electric power through the efficiency map.
  const double P_mech = T_mg * w;
  double P_mg = 0.0;
  if (P_mech != 0.0) {
    const Lookup eta = p.motor_efficiency(rpm, T_mg);
    diag.off_map_efficiency += eta.off_map;
    P_mg = P_mech > 0 ? P_mech / eta.value : P_mech * eta.value;
  }
  return {m, T_mg, friction, P_mg, T_whl_brk > 0};
}

BevStepSignals bev_battery_step(const BevParams& p, BevState& s, const BevMotorStep& motor,
                                double dt, PowertrainDiagnostics& diag) {
  const double P_mg = motor.mg_power_w;
  // (1.11)-(1.13) pack current: (Ns/Np) R I^2 - Ns Voc I + P_mg = 0, root of smaller magnitude,
  // written as 2P / (B + sqrt(D)) so that it stays exact as P -> 0 and for R = 0.
  const Lookup ocv = p.cell_ocv_v(s.soc_pct / 100.0);
  diag.off_map_ocv += ocv.off_map;
  const double Ns = p.cells_series;
  const double Np = p.cells_parallel;
  const double A = Ns / Np * p.cell_resistance_ohm;
  const double B = Ns * ocv.value;
  const double D = B * B - 4.0 * A * P_mg;
  if (D < 0) {
    fail(s, "negative discriminant in eq 1.13: the pack cannot deliver this power", P_mg, ocv.value,
         p.cell_resistance_ohm, "P_mg W, V_oc V, R ohm");
  }
  const double I = 2.0 * P_mg / (B + std::sqrt(D));
  const double P_batt = Ns * I * ocv.value;  // (1.15)

  const StepMotion& m = motor.motion;
  s.soc_pct -= I * dt / (p.cell_capacity_ah * Np * 3600.0) * 100.0;  // (1.14)
  s.energy_j += P_batt * dt;
  s.distance_m += m.mean_speed_mps * dt;
  ++s.step;

  return {m.mean_speed_mps,
          m.accel_mps2,
          m.mg_speed_radps,
          m.wheel_torque_nm,
          motor.mg_torque_nm,
          motor.friction_brake_torque_nm,
          P_mg,
          I,
          P_batt,
          s.soc_pct,
          s.energy_j,
          s.distance_m};
}

BevStepSignals bev_step(const BevParams& p, BevState& s, double v0, double v1, double dt,
                        PowertrainDiagnostics& diag) {
  return bev_battery_step(p, s, bev_motor_step(p, s, v0, v1, dt, diag), dt, diag);
}

std::optional<double> mpge(double distance_m, double energy_j) {
  if (!(energy_j > 0)) return std::nullopt;
  return distance_m / energy_j * kMpgeGamma;  // (1.16)
}

std::optional<double> wh_per_km(double distance_m, double energy_j) {
  if (!(distance_m > 0)) return std::nullopt;
  return (energy_j / 3600.0) / (distance_m / 1000.0);
}

}  // namespace ecosim
