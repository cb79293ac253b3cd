#pragma once
// Numerical trouble in the powertrain is counted here, per step in which it happened, and stored
// with each episode or cycle; it is never turned into NaN.
#include <array>
#include <cstdint>
#include <string_view>

namespace ecosim {

struct PowertrainDiagnostics {
  std::int64_t steps = 0;
  std::int64_t motor_torque_saturated = 0;  // demand above T_mgMax(w), eq 1.5
  std::int64_t brake_torque_saturated = 0;  // braking demand above T_brkMax, eq 1.6
  std::int64_t regen_torque_limited = 0;    // braking demand above T_mgRegLim(w), eq 1.7
  std::int64_t off_map_motor_envelope = 0;  // MG speed outside the T_mgMax axis
  std::int64_t off_map_efficiency = 0;      // (w, T) outside the efficiency map
  std::int64_t off_map_regen_fraction = 0;  // speed outside the regen-fraction axis
  std::int64_t off_map_ocv = 0;             // SOC outside the OCV axis

  static constexpr std::size_t kCount = 8;
  // (name, value) pairs in a fixed order, for printing and storage.
  std::array<std::pair<std::string_view, std::int64_t>, kCount> items() const;

  PowertrainDiagnostics& operator+=(const PowertrainDiagnostics& o) {
    steps += o.steps;
    motor_torque_saturated += o.motor_torque_saturated;
    brake_torque_saturated += o.brake_torque_saturated;
    regen_torque_limited += o.regen_torque_limited;
    off_map_motor_envelope += o.off_map_motor_envelope;
    off_map_efficiency += o.off_map_efficiency;
    off_map_regen_fraction += o.off_map_regen_fraction;
    off_map_ocv += o.off_map_ocv;
    return *this;
  }
};

}  // namespace ecosim
