#include "policy/fsm_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ecosim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double gap_of(const NeighbourInfo& n) { return n.present ? n.gap_m : kInf; }

Action nearest_action(double accel, int lane_change, const Kinematics& k) {
  if (lane_change > 0) return Action::MoveLeft;
  if (lane_change < 0) return Action::MoveRight;
  const std::array<std::pair<double, Action>, 5> levels = {
      {{0.0, Action::Maintain},
       {k.accel_mps2, Action::Accelerate},
       {-k.accel_mps2, Action::Decelerate},
       {k.hard_accel_mps2, Action::HardAccelerate},
       {-k.hard_accel_mps2, Action::HardDecelerate}}};
  Action best = Action::Maintain;
  double d = kInf;
  for (const auto& [a, act] : levels) {
    if (std::abs(accel - a) < d) {
      d = std::abs(accel - a);
      best = act;
    }
  }
  return best;
}

}  // namespace

std::string_view fsm_mode_name(FsmMode m) {
  static constexpr std::array<std::string_view, kFsmModes> names = {"A", "C", "L", "R", "P"};
  return names[static_cast<std::size_t>(m)];
}

// ACC acceleration towards a car in front: Kp (d - t_des v) + Kv (d gap / dt); a_max if there is
// none within t_cc v.
double FsmController::acc_towards(const NeighbourInfo& n, double v) const {
  if (!n.present || n.gap_m > p_.t_cc * v) return p_.a_max;
  return p_.kp * (n.gap_m - p_.t_des * v) + p_.kv * n.rate_mps;
}

FsmDecision FsmController::decide(const NeighbourScan& s, double v, int lane, int lanes,
                                  const Kinematics& k, int origin) {
  const bool changing = origin >= 0;
  const int moving = changing ? lane - origin : 0;  // +1 towards the left, -1 the right
  const NeighbourInfo& fc = s[Neighbour::Front];
  const double d_fc = gap_of(fc);
  const double a = acc_towards(fc, v);
  // A lane that does not exist is never the better one [chosen]; FSM17's a_max is for an empty
  // lane.
  const double a_l = lane < lanes - 1 ? acc_towards(s[Neighbour::FrontLeft], v) : -kInf;
  const double a_r = lane > 0 ? acc_towards(s[Neighbour::FrontRight], v) : -kInf;
  const bool p1 = d_fc < p_.t_cc * v - p_.d_over;
  const bool p2 = d_fc > p_.t_cc * v + p_.d_over;
  const bool p3l = a_l > a + p_.a_over;
  const bool p3r = a_r > a + p_.a_over && a_r > a_l;
  const bool p4l = gap_of(s[Neighbour::FrontLeft]) > p_.t_win * v &&
                   gap_of(s[Neighbour::RearLeft]) > p_.t_win * v;
  const bool p4r = gap_of(s[Neighbour::FrontRight]) > p_.t_win * v &&
                   gap_of(s[Neighbour::RearRight]) > p_.t_win * v;
  const bool p4c = d_fc > p_.t_win * v;
  const bool p5 = !changing;
  // Mid-change, the target is the own lane and the origin a side lane.
  const bool p6l = moving > 0 ? !s.own_overlap : lane < lanes - 1 && !s.left_overlap;
  const bool p6r = moving < 0 ? !s.own_overlap : lane > 0 && !s.right_overlap;

  const FsmMode before = mode_;
  switch (mode_) {  // transitions at the start of the step
    case FsmMode::A:
      if (p2) {
        mode_ = FsmMode::C;
      } else if (p3l && p4l && p4c && p6l) {
        mode_ = FsmMode::L;
      } else if (p3r && p4r && p4c && p6r) {
        mode_ = FsmMode::R;
      }
      break;
    case FsmMode::C:
      if (p1) mode_ = FsmMode::A;
      break;
    case FsmMode::L:
      if (p5)
        mode_ = FsmMode::A;
      else if (!p6l)
        mode_ = FsmMode::P;
      break;
    case FsmMode::R:
      if (p5)
        mode_ = FsmMode::A;
      else if (!p6r)
        mode_ = FsmMode::P;
      break;
    case FsmMode::P:
      if (p5)
        mode_ = FsmMode::A;  // [chosen]: P is entered mid-change and ends at a lane centre
      else if (p6r)
        mode_ = FsmMode::R;
      else if (p6l)
        mode_ = FsmMode::L;
      break;
  }
  double accel = a;
  int change = 0;
  if (mode_ == FsmMode::C) accel = p_.kc * (k.speed_max_mps - v);
  if (!changing) {
    if (mode_ == FsmMode::L) change = p6l ? +1 : 0;
    if (mode_ == FsmMode::R) change = p6r ? -1 : 0;
  } else if (mode_ == FsmMode::P) {
    // Back to the origin if there is room there, else on (SUMO cannot hold a car on the line).
    // With changes of at most 2 steps, the next decision is at a lane centre, where P -> A: P's
    // own exits to R and L mid-change are never taken.
    const bool origin_room = moving > 0 ? p6r : p6l;
    change = origin_room ? -moving : 0;
  }
  const FsmTrace trace{before, mode_, p1,  p2,   p3l, p3r, p4l, p4c,  p4r,
                       p5,     p6l,   p6r, d_fc, a,   a_l, a_r, accel};
  // FSM17's acceleration is applied directly (spec section 4). With the traction limit on the ego
  // (kinematics.powertrain_limit all or ego, the default), ecosim adds no bound of its own: the
  // motor and the brakes bound it (issue 32; the -5 m/s^2 of the action set had cut the ACC's
  // braking when a car cut in). Without the limit, the world before issue 30, it stays clamped to
  // +-hard_accel_mps2 as it was, so that that world's runs keep their identity.
  if (k.powertrain_limit == PowertrainLimit::None) {
    accel = std::clamp(accel, -k.hard_accel_mps2, k.hard_accel_mps2);
  }
  return {accel, change, mode_, nearest_action(accel, change, k), trace};
}

}  // namespace ecosim
