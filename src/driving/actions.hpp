#pragma once
// The seven actions of the level-k simulator (paper section 1.4.2, spec section 2) and their masks.
#include <array>
#include <cstdint>
#include <string_view>

namespace ecosim {

enum class Action : std::uint8_t {
  Maintain = 0,
  Accelerate = 1,
  Decelerate = 2,
  HardAccelerate = 3,
  HardDecelerate = 4,
  MoveLeft = 5,
  MoveRight = 6,
};
inline constexpr int kActionCount = 7;

std::string_view action_name(Action a);  // "maintain", "accelerate", ...

// Whose speed over a step is limited to what its powertrain can deliver (spec section 8, the
// traction limit): every vehicle's [chosen], the ego's alone, or nobody's (the paper's backward
// model, which lets a car follow a command its motor cannot give: the world before issue 30).
enum class PowertrainLimit : std::uint8_t { All, Ego, None };

struct Kinematics {
  double dt_s = 1.0;             // [paper]
  double speed_min_mps = 17.22;  // [FSM17]
  double speed_max_mps = 27.22;  // [FSM17]
  double accel_mps2 = 2.5;       // [chosen] accelerate / decelerate
  double hard_accel_mps2 = 5.0;  // [chosen] hard accelerate / hard decelerate
  double lane_change_s = 2.0;    // [FSM17] at constant lateral speed; 1 s: within the step
  PowertrainLimit powertrain_limit = PowertrainLimit::All;  // [chosen]
};

// Steps a lane change lasts: lane_change_s / dt_s, rounded (1 or 2; the configuration checks).
int lane_change_steps(const Kinematics& k);

double action_acceleration(Action a, const Kinematics& k);
// v(t+1) = clamp(v(t) + a dt, v_min, v_max).
double commanded_speed(double speed, Action a, const Kinematics& k);
// The lane at the end of the step: one to the left (higher index) or right, else unchanged.
int commanded_lane(int lane, Action a);

// Bit i set: action i may be chosen.
class ActionMask {
 public:
  static ActionMask all() { return ActionMask(0x7F); }
  bool allowed(Action a) const { return (bits_ >> static_cast<int>(a)) & 1u; }
  void forbid(Action a) { bits_ &= static_cast<std::uint8_t>(~(1u << static_cast<int>(a))); }
  std::uint8_t bits() const { return bits_; }
  int count() const;

 private:
  explicit ActionMask(std::uint8_t b) : bits_(b) {}
  std::uint8_t bits_;
};

// Masks (spec section 2): a lane change into a lane that does not exist or that holds a car
// overlapping the vehicle longitudinally, and a speed action that cannot change the speed because
// it is at the bound. Maintain is always allowed. A lane change is committed [chosen]: while one
// is under way (`changing_lane`), neither move is allowed, so the driver chooses only its speed
// and the change goes on.
ActionMask action_mask(double speed, int lane, int lanes, bool left_occupied, bool right_occupied,
                       const Kinematics& k, bool changing_lane = false);

}  // namespace ecosim
