#include "powertrain/diagnostics.hpp"

namespace ecosim {

std::array<std::pair<std::string_view, std::int64_t>, PowertrainDiagnostics::kCount>
PowertrainDiagnostics::items() const {
  return {{{"steps", steps},
           {"motor_torque_saturated", motor_torque_saturated},
           {"brake_torque_saturated", brake_torque_saturated},
           {"regen_torque_limited", regen_torque_limited},
           {"off_map_motor_envelope", off_map_motor_envelope},
           {"off_map_efficiency", off_map_efficiency},
           {"off_map_regen_fraction", off_map_regen_fraction},
           {"off_map_ocv", off_map_ocv}}};
}

}  // namespace ecosim
