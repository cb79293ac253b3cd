#pragma once
// The finite-state-machine benchmark controller of M. Zhang, N. Li, A. Girard and I. Kolmanovsky,
// "A finite state machine based automated driving controller and its stochastic optimization",
// ASME DSCC 2017 (spec section 4). Five modes: A adaptive cruise, C cruise, L / R lane change,
// P lane-change pause. Its acceleration is continuous, not one of the seven actions.
//
// Our reading on the discrete ring [chosen, docs/fsm.md]: a lane change completes within one step,
// so "at a lane centre" (p5) holds at the start of every step and L / R last one step; "room on the
// left / right" (p6) means the adjacent lane exists and holds no car alongside; a missing front car
// is at infinite distance; a missing lane has a_l (a_r) = -infinity, so that it never makes the
// other side look worse; the acceleration is clamped to +-hard_accel_mps2.
#include <array>
#include <string_view>

#include "driving/actions.hpp"
#include "driving/neighbours.hpp"

namespace ecosim {

enum class FsmMode { A = 0, C, L, R, P };
inline constexpr int kFsmModes = 5;
std::string_view fsm_mode_name(FsmMode m);

struct FsmParams {  // [FSM17]
  double kc = 0.3, kp = 0.1, kv = 0.1;
  double t_des = 2.0, t_cc = 3.5, d_over = 3.0, a_over = 2.0, t_win = 1.0, d_side = 1.8;
  double a_max = 4.0;
};

struct FsmDecision {
  double accel_mps2;
  int lane_change;  // +1 left, -1 right, 0 none
  FsmMode mode;     // the mode that produced this step
  Action nearest;   // the closest of the seven actions, for the reward's effort term and records
};

class FsmController {
 public:
  explicit FsmController(FsmParams p = {}) : p_(p) {}
  void reset() { mode_ = FsmMode::A; }
  FsmDecision decide(const NeighbourScan& scan, double speed, int lane, int lanes,
                     const Kinematics& k);
  FsmMode mode() const { return mode_; }

 private:
  double acc_towards(const NeighbourInfo& n, double speed) const;
  FsmParams p_;
  FsmMode mode_ = FsmMode::A;
};

}  // namespace ecosim
