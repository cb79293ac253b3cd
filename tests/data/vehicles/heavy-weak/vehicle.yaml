# A test vehicle, heavier than the Leaf-40-like one and with a weaker motor, for the energy-balance
# property test (tests/config/energy_balance_test.cpp): on it the traction limit cuts far more
# commands, and below about 21 m/s even "accelerate" (+2.5 m/s^2) is beyond the motor. Not a real
# car: the Leaf's maps (efficiency, regeneration fade, cell OCV) with its own envelope, mass and
# road load.
name: heavy-weak
description: test vehicle, 2400 kg, 200 N m / 60 kW motor (not a real car)
mass_kg: 2400
road_load:
  a_n: 180
  b_n_per_mps: 4.0
  c_n_per_mps2: 0.55
wheel_radius_m: 0.33
final_drive_ratio: 8.19
driveline_efficiency: 0.95
motor:
  max_torque_map: motor_envelope.csv   # 200 N m to 2865 rpm, then 60 kW
  efficiency_map: ../../../../data/vehicles/leaf40/motor_leaf40_eff_fastsim.csv
  regen_torque_max_nm: 200
  regen_power_max_w: 50000
brake:
  max_wheel_torque_nm: 8000
regen:
  speed_fraction_map: ../../../../data/vehicles/leaf40/regen_fraction_fastsim.csv
  soc_derate_start_pct: 90
  soc_derate_end_pct: 98
battery:
  cells_series: 96
  cells_parallel: 2
  cell_capacity_ah: 56.3
  cell_ocv_map: ../../../../data/vehicles/leaf40/battery_cell_ocv_ptbs_datasheet.csv
  cell_resistance_ohm: 0.0016
