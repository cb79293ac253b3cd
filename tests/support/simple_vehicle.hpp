#pragma once
// A vehicle with round numbers, so that every equation can be checked against values worked out
// by hand (the test files show the arithmetic):
//   M = 1000 kg, r = 0.5 m, g = 10, eta_gear = 1 (the paper's equations exactly),
//   road load 100 N flat (b = c = 0), so T_l = 50 N m at the wheels whenever V > 0;
//   T_mgMax = 205 N m at every speed; eta = 0.9 everywhere;
//   T_mgRegLim = min(100 N m, regen_power_max / w) with regen_power_max = 1e9 W (torque-limited);
//   T_brkMax = 5000 N m; regen fraction rising linearly from 0 at 0 m/s to 1 at 10 m/s;
//   SOC derate from 90 % to 98 %; 100 cells in series, 1 in parallel, 50 Ah,
//   V_oc = 4.0 V flat, R = 1 mOhm per cell. Then (Ns/Np) R = 0.1 and Ns V_oc = 400 V.
#include "powertrain/bev_params.hpp"

namespace ecosim::test {

inline BevParams simple_vehicle() {
  BevParams p;
  p.name = "simple";
  p.mass_kg = 1000;
  p.road_load_a_n = 100;
  p.road_load_b_n_per_mps = 0;
  p.road_load_c_n_per_mps2 = 0;
  p.wheel_radius_m = 0.5;
  p.final_drive_ratio = 10;
  p.driveline_efficiency = 1.0;
  p.motor_max_torque_nm = Table1D(Eigen::Vector2d(0, 100000), Eigen::Vector2d(205, 205), "tmax");
  p.motor_efficiency = Table2D(Eigen::Vector2d(0, 100000), Eigen::Vector2d(-1000, 1000),
                               Eigen::Matrix2d::Constant(0.9), "eta");
  p.regen_torque_max_nm = 100;
  p.regen_power_max_w = 1e9;
  p.brake_torque_max_nm = 5000;
  p.regen_fraction =
      Table1D(Eigen::Vector3d(0, 10, 100), Eigen::Vector3d(0, 1, 1), "regen_fraction");
  p.regen_soc_derate_start_pct = 90;
  p.regen_soc_derate_end_pct = 98;
  p.cells_series = 100;
  p.cells_parallel = 1;
  p.cell_capacity_ah = 50;
  p.cell_ocv_v = Table1D(Eigen::Vector2d(0, 1), Eigen::Vector2d(4, 4), "ocv");
  p.cell_resistance_ohm = 0.001;
  return p;
}

}  // namespace ecosim::test
