#include "driving/actions.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace ecosim {

std::string_view action_name(Action a) {
  static constexpr std::array<std::string_view, kActionCount> names = {
      "maintain",        "accelerate", "decelerate", "hard_accelerate",
      "hard_decelerate", "move_left",  "move_right"};
  return names[static_cast<std::size_t>(a)];
}

double action_acceleration(Action a, const Kinematics& k) {
  switch (a) {
    case Action::Accelerate:
      return k.accel_mps2;
    case Action::Decelerate:
      return -k.accel_mps2;
    case Action::HardAccelerate:
      return k.hard_accel_mps2;
    case Action::HardDecelerate:
      return -k.hard_accel_mps2;
    default:
      return 0.0;
  }
}

double commanded_speed(double speed, Action a, const Kinematics& k) {
  return std::clamp(speed + action_acceleration(a, k) * k.dt_s, k.speed_min_mps, k.speed_max_mps);
}

int commanded_lane(int lane, Action a) {
  if (a == Action::MoveLeft) return lane + 1;
  if (a == Action::MoveRight) return lane - 1;
  return lane;
}

int ActionMask::count() const { return std::popcount(bits_); }

int lane_change_steps(const Kinematics& k) {
  return static_cast<int>(std::lround(k.lane_change_s / k.dt_s));
}

ActionMask action_mask(double speed, int lane, int lanes, bool left_occupied, bool right_occupied,
                       const Kinematics& k, bool changing_lane) {
  ActionMask m = ActionMask::all();
  if (changing_lane || lane >= lanes - 1 || left_occupied) m.forbid(Action::MoveLeft);
  if (changing_lane || lane <= 0 || right_occupied) m.forbid(Action::MoveRight);
  if (speed >= k.speed_max_mps) {
    m.forbid(Action::Accelerate);
    m.forbid(Action::HardAccelerate);
  }
  if (speed <= k.speed_min_mps) {
    m.forbid(Action::Decelerate);
    m.forbid(Action::HardDecelerate);
  }
  return m;
}

}  // namespace ecosim
