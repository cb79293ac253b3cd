#include "powertrain/motor_step_cache.hpp"

#include "powertrain/step_motion.hpp"

namespace ecosim {

BevStepSignals MotorStepCache::step(const BevParams& p, BevState& state, double v0, double v1,
                                    double dt, PowertrainDiagnostics& diag) {
  if (kept_ && vehicle_ == &p && v0 == v0_ && v1 == v1_ && dt == dt_) {
    ++hits_;
    diag += counted_;
  } else {
    counted_ = {};
    motor_ = bev_motor_step(p, state, v0, v1, dt, counted_);
    diag += counted_;
    vehicle_ = &p;
    v0_ = v0, v1_ = v1, dt_ = dt;
    kept_ = !motor_.uses_soc;
    wheel_work_j_ = ecosim::wheel_work_j(p, v0, v1, dt);
  }
  return bev_battery_step(p, state, motor_, dt, diag);
}

}  // namespace ecosim
