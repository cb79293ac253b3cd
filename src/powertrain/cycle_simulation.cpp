#include "powertrain/cycle_simulation.hpp"

namespace ecosim {

CycleResult simulate_cycle(const BevParams& params, const DriveCycle& cycle, double soc_start_pct) {
  CycleResult out;
  out.soc_start_pct = soc_start_pct;
  out.final_state.soc_pct = soc_start_pct;
  out.steps.reserve(cycle.speed_mps.size());
  for (std::size_t k = 1; k < cycle.speed_mps.size(); ++k) {
    out.steps.push_back(bev_step(params, out.final_state, cycle.speed_mps[k - 1],
                                 cycle.speed_mps[k], cycle.dt_s, out.diagnostics));
  }
  return out;
}

}  // namespace ecosim
