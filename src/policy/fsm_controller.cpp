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

namespace {

// FSM17's transitions at the start of the step, from the conditions p1-p6 of the trace.
FsmMode next_mode(FsmMode m, const FsmTrace& t) {
  switch (m) {
    case FsmMode::A:
      if (t.p2) return FsmMode::C;
      if (t.p3l && t.p4l && t.p4c && t.p6l) return FsmMode::L;
      if (t.p3r && t.p4r && t.p4c && t.p6r) return FsmMode::R;
      return m;
    case FsmMode::C:
      return t.p1 ? FsmMode::A : m;
    case FsmMode::L:
      if (t.p5) return FsmMode::A;
      return !t.p6l ? FsmMode::P : m;
    case FsmMode::R:
      if (t.p5) return FsmMode::A;
      return !t.p6r ? FsmMode::P : m;
    case FsmMode::P:
      if (t.p5) return FsmMode::A;  // [chosen]: P is entered mid-change and ends at a lane centre
      if (t.p6r) return FsmMode::R;
      if (t.p6l) return FsmMode::L;
      return m;
  }
  return m;
}

// The lane to head for in mode m (relative: +1 left, -1 right, 0 none or go on).
int lane_change_of(FsmMode m, const FsmTrace& t, bool changing, int moving) {
  if (!changing) {
    if (m == FsmMode::L) return t.p6l ? +1 : 0;
    if (m == FsmMode::R) return t.p6r ? -1 : 0;
    return 0;
  }
  if (m != FsmMode::P) return 0;
  // Back to the origin if there is room there, else on (SUMO cannot hold a car on the line).
  // With changes of at most 2 steps, the next decision is at a lane centre, where P -> A: P's
  // own exits to R and L mid-change are never taken.
  const bool origin_room = moving > 0 ? t.p6r : t.p6l;
  return origin_room ? -moving : 0;
}

}  // namespace

// The conditions p1-p6 and the accelerations they compare, for a car in `lane` (mid-change when
// origin >= 0, the lane it came from).
FsmTrace FsmController::conditions(const NeighbourScan& s, double v, int lane, int lanes,
                                   int origin) const {
  const bool changing = origin >= 0;
  const int moving = changing ? lane - origin : 0;  // +1 towards the left, -1 the right
  FsmTrace t;
  const NeighbourInfo& fc = s[Neighbour::Front];
  t.d_fc_m = gap_of(fc);
  t.a_acc_mps2 = acc_towards(fc, v);
  // A lane that does not exist is never the better one [chosen]; FSM17's a_max is for an empty
  // lane.
  t.a_l_mps2 = lane < lanes - 1 ? acc_towards(s[Neighbour::FrontLeft], v) : -kInf;
  t.a_r_mps2 = lane > 0 ? acc_towards(s[Neighbour::FrontRight], v) : -kInf;
  const double a = t.a_acc_mps2, a_l = t.a_l_mps2, a_r = t.a_r_mps2, d_fc = t.d_fc_m;
  t.p1 = d_fc < p_.t_cc * v - p_.d_over;
  t.p2 = d_fc > p_.t_cc * v + p_.d_over;
  t.p3l = a_l > a + p_.a_over;
  t.p3r = a_r > a + p_.a_over && a_r > a_l;
  t.p4l = gap_of(s[Neighbour::FrontLeft]) > p_.t_win * v &&
          gap_of(s[Neighbour::RearLeft]) > p_.t_win * v;
  t.p4r = gap_of(s[Neighbour::FrontRight]) > p_.t_win * v &&
          gap_of(s[Neighbour::RearRight]) > p_.t_win * v;
  t.p4c = d_fc > p_.t_win * v;
  t.p5 = !changing;
  // Mid-change, the target is the own lane and the origin a side lane.
  t.p6l = moving > 0 ? !s.own_overlap : lane < lanes - 1 && !s.left_overlap;
  t.p6r = moving < 0 ? !s.own_overlap : lane > 0 && !s.right_overlap;
  return t;
}

FsmDecision FsmController::decide(const NeighbourScan& s, double v, int lane, int lanes,
                                  const Kinematics& k, int origin) {
  const bool changing = origin >= 0;
  const int moving = changing ? lane - origin : 0;  // +1 towards the left, -1 the right
  FsmTrace trace = conditions(s, v, lane, lanes, origin);
  trace.mode_before = mode_;
  mode_ = next_mode(mode_, trace);
  trace.mode = mode_;
  double accel = mode_ == FsmMode::C ? p_.kc * (k.speed_max_mps - v) : trace.a_acc_mps2;
  trace.a_wanted_mps2 = accel;
  const int change = lane_change_of(mode_, trace, changing, moving);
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
