# Leaf-40-like default vehicle: Nissan Leaf ZE1 40 kWh (MY2018-22).
# Values and sources: spec section 8 (../../../docs/vehicle-file.md lists every key).
# Provenance of the maps: SOURCE.md in this directory. [chosen] marks our own choices.
name: Leaf-40-like
description: Nissan Leaf ZE1 40 kWh, EPA 2022 test data; maps from FASTSim and MathWorks PTBS
mass_kg: 1757.7              # EPA equivalent test weight
road_load:                   # EPA target coast-down coefficients, forces
  a_n: 115.16
  b_n_per_mps: 3.4319
  c_n_per_mps2: 0.43293
wheel_radius_m: 0.3108       # from EPA N/V and axle ratio
final_drive_ratio: 8.19
driveline_efficiency: 0.97   # [chosen]; 1.0 gives the paper's equations exactly
motor:
  max_torque_map: motor_leaf40_envelope.csv     # T_mgMax(w): 320 N m to 3283 rpm, then 110 kW
  efficiency_map: motor_leaf40_eff_fastsim.csv  # eta(w, T), motor + inverter, both directions
  regen_torque_max_nm: 320   # [chosen] T_mgRegLim(w) = min(320 N m, 80 kW / w)
  regen_power_max_w: 80000   # [chosen]
brake:
  max_wheel_torque_nm: 6000  # [chosen] T_brkMax
regen:
  speed_fraction_map: regen_fraction_fastsim.csv  # FASTSim low-speed fade
  soc_derate_start_pct: 90   # [chosen] full regeneration up to 90 % SOC ...
  soc_derate_end_pct: 98     # [chosen] ... falling linearly to none at 98 %
battery:
  cells_series: 96           # pack data
  cells_parallel: 2
  cell_capacity_ah: 56.3
  cell_ocv_map: battery_cell_ocv_ptbs_datasheet.csv  # made monotone on load
  cell_resistance_ohm: 0.0016  # [chosen] flat over SOC
