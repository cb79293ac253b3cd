#pragma once
// Drives the powertrain through a whole drive cycle, one step per pair of samples.
#include <vector>

#include "powertrain/bev_powertrain.hpp"
#include "powertrain/drive_cycle.hpp"

namespace ecosim {

struct CycleResult {
  double soc_start_pct = 0;
  BevState final_state;
  PowertrainDiagnostics diagnostics;
  std::vector<BevStepSignals> steps;  // steps[k] goes from sample k to sample k + 1
};

CycleResult simulate_cycle(const BevParams& params, const DriveCycle& cycle, double soc_start_pct);

}  // namespace ecosim
