#include "results/cycle_results.hpp"

#include "results/insert_statement.hpp"
#include "results/results_schema.hpp"

namespace ecosim {

std::int64_t write_cycle_results(SqliteDb& db, const RunRecord& run, const std::string& vehicle,
                                 const DriveCycle& cycle, const CycleResult& r) {
  ensure_results_schema(db);
  SqliteTransaction tx(db);
  const std::int64_t id = insert_run(db, run);
  const BevState& end = r.final_state;
  std::vector<std::string> cols = {"run_id",        "cycle",      "vehicle",   "duration_s",
                                   "distance_m",    "energy_j",   "wh_per_km", "mpge",
                                   "soc_start_pct", "soc_end_pct"};
  for (const auto& [name, value] : r.diagnostics.items())
    cols.push_back("diag_" + std::string(name));
  InsertStatement sum(db, "cycle_results", cols);
  sum.set("run_id", id).set("cycle", cycle.name).set("vehicle", vehicle);
  sum.set("duration_s", cycle.duration_s()).set("distance_m", end.distance_m);
  sum.set("energy_j", end.energy_j).set("wh_per_km", wh_per_km(end.distance_m, end.energy_j));
  sum.set("mpge", mpge(end.distance_m, end.energy_j));
  sum.set("soc_start_pct", r.soc_start_pct).set("soc_end_pct", end.soc_pct);
  for (const auto& [name, value] : r.diagnostics.items())
    sum.set("diag_" + std::string(name), value);
  sum.insert();

  InsertStatement st(
      db, "powertrain_steps",
      {"run_id", "step", "time_s", "speed_start_mps", "speed_end_mps", "mg_speed_radps",
       "wheel_torque_nm", "mg_torque_nm", "friction_brake_torque_nm", "mg_power_w",
       "battery_current_a", "battery_power_w", "soc_pct", "energy_j", "distance_m"});
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const BevStepSignals& s = r.steps[k];
    st.set("run_id", id).set("step", static_cast<std::int64_t>(k));
    st.set("time_s", cycle.time_s[k + 1]).set("speed_start_mps", cycle.speed_mps[k]);
    st.set("speed_end_mps", cycle.speed_mps[k + 1]).set("mg_speed_radps", s.mg_speed_radps);
    st.set("wheel_torque_nm", s.wheel_torque_nm).set("mg_torque_nm", s.mg_torque_nm);
    st.set("friction_brake_torque_nm", s.friction_brake_torque_nm);
    st.set("mg_power_w", s.mg_power_w).set("battery_current_a", s.battery_current_a);
    st.set("battery_power_w", s.battery_power_w).set("soc_pct", s.soc_pct);
    st.set("energy_j", s.energy_j).set("distance_m", s.distance_m);
    st.insert();
  }
  tx.commit();
  return id;
}

}  // namespace ecosim
