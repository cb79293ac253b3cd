#pragma once
// The finite-state-machine benchmark controller of M. Zhang, N. Li, A. Girard and I. Kolmanovsky,
// "A finite state machine based automated driving controller and its stochastic optimization",
// ASME DSCC 2017 (spec section 4). Five modes: A adaptive cruise, C cruise, L / R lane change,
// P lane-change pause. Its acceleration is continuous, not one of the seven actions.
//
// Our reading on the discrete ring [chosen, docs/fsm.md]: a lane change of 2 s puts the car on the
// lane line after one step, so "at a lane centre" (p5) fails exactly there, and L / R last two
// steps (one with a change of 1 s, where p5 always holds); "room on the left / right" (p6) means,
// at a lane centre, that the adjacent lane exists and holds no car alongside, and in the middle of
// a change, that the lane on that side (the target: now the car's own lane; or the origin) holds
// no other car alongside. L -> P when the target's room vanishes mid-change; in P the car goes
// back to its origin if there is room there (FSM17's P -> R after a left change) and else goes
// on, since SUMO cannot hold a car on the line; P ends at the lane centre it reaches next step
// (P -> A on p5). A missing front car is at infinite distance; a missing lane has a_l (a_r) =
// -infinity, so that it never makes the other side look worse; the acceleration is applied as
// FSM17 computes it, bounded only by the vehicle (the traction limit; clamped to
// +-hard_accel_mps2 in the world without it), and L, R and P keep the adaptive-cruise
// acceleration [FSM17].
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

// What the controller evaluated at one decision, for tracing its collisions against FSM17
// (results table fsm_steps, docs/fsm.md): the mode before the transition, every condition, and
// the accelerations it compared and asked for.
struct FsmTrace {
  FsmMode mode_before = FsmMode::A;
  FsmMode mode = FsmMode::A;  // after the transition: the mode that acts in the step
  bool p1 = false, p2 = false, p3l = false, p3r = false, p4l = false, p4c = false, p4r = false,
       p5 = false, p6l = false, p6r = false;
  double d_fc_m = 0;      // the front-centre gap the conditions used (infinity: none)
  double a_acc_mps2 = 0;  // the adaptive cruise's acceleration towards that car (a_max: none)
  double a_l_mps2 = 0;    // a_l, a_r (-infinity for a lane that does not exist)
  double a_r_mps2 = 0;
  double a_wanted_mps2 = 0;  // the mode's acceleration, before any bound
};

struct FsmDecision {
  double accel_mps2;
  int lane_change;  // the lane to head for, relative to the lane index: +1 left, -1 right, 0 none
                    // (in the middle of a change: 0 goes on, towards the origin takes it back)
  FsmMode mode;     // the mode that produced this step
  Action nearest;   // the closest of the seven actions, for the reward's effort term and records
  FsmTrace trace;
};

class FsmController {
 public:
  explicit FsmController(FsmParams p = {}) : p_(p) {}
  void reset() { mode_ = FsmMode::A; }
  // `origin`: the lane a change under way came from (other_lane of the car's state), else -1.
  FsmDecision decide(const NeighbourScan& scan, double speed, int lane, int lanes,
                     const Kinematics& k, int origin = -1);
  FsmMode mode() const { return mode_; }

 private:
  double acc_towards(const NeighbourInfo& n, double speed) const;
  FsmTrace conditions(const NeighbourScan& scan, double speed, int lane, int lanes,
                      int origin) const;
  FsmParams p_;
  FsmMode mode_ = FsmMode::A;
};

}  // namespace ecosim
