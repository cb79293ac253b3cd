#pragma once
// Parameters of the backward BEV powertrain model (paper eqs 1.1-1.16, spec section 8). Built once
// from a vehicle file (config/vehicle_file.hpp) and never changed while a simulation runs.
#include <string>

#include "powertrain/lookup_table.hpp"

namespace ecosim {

struct BevParams {
  std::string name;
  // Vehicle and road load: F_load = a + b V + c V^2 (EPA coast-down forces), T_l = r F_load.
  double mass_kg = 0;
  double road_load_a_n = 0;
  double road_load_b_n_per_mps = 0;
  double road_load_c_n_per_mps2 = 0;
  double wheel_radius_m = 0;
  double final_drive_ratio = 0;
  // [chosen] extension: divides motoring torque, multiplies regenerated torque; 1 = the paper.
  double driveline_efficiency = 1.0;
  // Motor / generator.
  Table1D motor_max_torque_nm;     // T_mgMax over MG speed in rpm
  Table2D motor_efficiency;        // eta over (MG speed rpm, MG torque N m), both directions
  double regen_torque_max_nm = 0;  // T_mgRegLim(w) = min(regen_torque_max, regen_power_max / w)
  double regen_power_max_w = 0;
  // Friction brakes: T_brkMax at the wheels.
  double brake_torque_max_nm = 0;
  // F_reg(V, SOC) = regen_fraction(V) * derate(SOC); derate is 1 up to soc_derate_start and falls
  // linearly to 0 at soc_derate_end.
  Table1D regen_fraction;  // over vehicle speed in m/s
  double regen_soc_derate_start_pct = 90;
  double regen_soc_derate_end_pct = 98;
  // Battery pack of cells_series x cells_parallel identical cells.
  int cells_series = 0;
  int cells_parallel = 0;
  double cell_capacity_ah = 0;
  Table1D cell_ocv_v;  // open-circuit voltage over SOC as a fraction in [0, 1]
  double cell_resistance_ohm = 0;
};

}  // namespace ecosim
