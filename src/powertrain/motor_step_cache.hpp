#pragma once
// bev_step for one vehicle, with the motor side of its last step kept for the next: a car that
// holds its speed repeats the same motion step after step (every level-0 car, and most cars of any
// level most of the time), and eqs 1.1-1.10, with their two map lookups, are most of a step's
// cost (issue 31). Only a step that does not brake is kept, because the regeneration depends on the
// SOC. The results are bev_step's to the bit (motor_step_cache_test).
#include "powertrain/bev_powertrain.hpp"

namespace ecosim {

class MotorStepCache {
 public:
  BevStepSignals step(const BevParams& p, BevState& state, double v0, double v1, double dt,
                      PowertrainDiagnostics& diag);
  // The wheels' work of the last step (wheel_work_j), for the energy-balance check.
  double wheel_work_j() const { return wheel_work_j_; }
  // Steps whose motor side was reused, since this cache was made.
  long long hits() const { return hits_; }

 private:
  const BevParams* vehicle_ = nullptr;
  double v0_ = 0, v1_ = 0, dt_ = 0;
  bool kept_ = false;
  BevMotorStep motor_{};
  PowertrainDiagnostics counted_{};  // what the motor side counted
  double wheel_work_j_ = 0;
  long long hits_ = 0;
};

}  // namespace ecosim
