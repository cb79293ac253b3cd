#include "powertrain/traction_limit.hpp"

#include <algorithm>
#include <cmath>

#include "powertrain/step_motion.hpp"

namespace ecosim {
namespace {

// The larger root of c u^2 + b u + k = 0 (c >= 0), in the form that keeps its digits when b^2
// dwarfs 4 c k; NaN when there is none.
double larger_root(double c, double b, double k) {
  if (c == 0) return b != 0 ? -k / b : std::nan("");
  const double d = b * b - 4 * c * k;
  if (d < 0) return std::nan("");
  const double s = std::sqrt(d);
  // q = -(b + sign(b) s) / 2; the roots are q / c and k / q.
  if (b >= 0) {
    const double q = -0.5 * (b + s);
    return q != 0 ? std::max(q / c, k / q) : 0.0;
  }
  const double q = -0.5 * (b - s);
  return std::max(q / c, k / q);
}

// Moves v towards `to` by rounding-sized steps, doubling each time, until ok(v); the closed form
// lands within a few ulps of the boundary, so this takes one or two steps when it is needed at all.
template <class Ok>
double step_inside(double v, double to, Ok ok) {
  double step = std::max(1e-12, std::abs(v) * 4e-16);
  for (int i = 0; i < 200 && !ok(v); ++i) {
    v = to < v ? std::max(to, v - step) : std::min(to, v + step);
    step *= 2;
  }
  return v;
}

}  // namespace

TractionLimit::TractionLimit(const BevParams& p)
    : p_(p),
      rpm_per_mps_(p.final_drive_ratio / p.wheel_radius_m * kRadPerSecToRpm),
      torque_to_n_(p.final_drive_ratio * p.driveline_efficiency / p.wheel_radius_m) {
  const auto& x = p.motor_max_torque_nm.x();
  const auto& y = p.motor_max_torque_nm.y();
  x_rpm_.assign(x.data(), x.data() + x.size());
  y_nm_.assign(y.data(), y.data() + y.size());
  // A linear interpolation stays within its two points' values, which a relative margin of 1e-12
  // keeps clear of the rounding of that interpolation.
  floor_nm_ = *std::min_element(y_nm_.begin(), y_nm_.end());
  floor_nm_ -= 1e-12 * std::abs(floor_nm_);
}

bool TractionLimit::motor_allows(const StepMotion& m) const {
  // bev_step's (1.5), to the bit.
  const double demand = m.wheel_torque_nm / (p_.final_drive_ratio * p_.driveline_efficiency);
  if (demand <= floor_nm_) return true;
  return !(demand > p_.motor_max_torque_nm(m.mg_speed_rpm).value);
}

bool TractionLimit::motor_can(double v0, double v1, double dt) const {
  const StepMotion m = step_motion(p_, v0, v1, dt);
  return !(m.wheel_torque_nm > 0) || motor_allows(m);
}

bool TractionLimit::brakes_can(double v0, double v1, double dt) const {
  const StepMotion m = step_motion(p_, v0, v1, dt);
  return !(-m.wheel_torque_nm > p_.brake_torque_max_nm);  // bev_step's (1.6)
}

// The motor's boundary in the mean speed u = (v0 + v1) / 2: the root of
//   G(u) = 2 M (u - v0) / dt + F(u) - K T(kappa u),   K = g eta_gear / r, kappa = rpm per m/s,
// which rises with u (M / dt dwarfs the slopes of F and of the envelope). T is linear on each cell
// of the table and constant beyond its ends (the table holds its edge values), so G is a quadratic
// on each cell: find the cell where G changes sign, walking down from the commanded speed's, and
// solve it there.
double TractionLimit::motor_bound(double v0, double v1, double dt) const {
  const double M = p_.mass_kg, a = p_.road_load_a_n, b = p_.road_load_b_n_per_mps;
  const double c = p_.road_load_c_n_per_mps2, K = torque_to_n_, kappa = rpm_per_mps_;
  const int n = static_cast<int>(x_rpm_.size());
  const auto G_at_point = [&](int j) {  // G where the MG speed is the table's point j
    const double u = x_rpm_[static_cast<std::size_t>(j)] / kappa;
    return 2 * M * (u - v0) / dt + road_load_n(p_, u) - K * y_nm_[static_cast<std::size_t>(j)];
  };
  // Cell j: between points j and j + 1; -1 below the first point, n - 1 beyond the last.
  const double rpm = 0.5 * (v0 + v1) * kappa;
  int j =
      static_cast<int>(std::upper_bound(x_rpm_.begin(), x_rpm_.end(), rpm) - x_rpm_.begin()) - 1;
  while (j >= 0 && G_at_point(j) > 0) --j;
  double alpha = 0, beta = 0;  // T = alpha + beta rpm on cell j
  if (j < 0) {
    alpha = y_nm_.front();
  } else if (j >= n - 1) {
    alpha = y_nm_.back();
  } else {
    const auto i = static_cast<std::size_t>(j);
    beta = (y_nm_[i + 1] - y_nm_[i]) / (x_rpm_[i + 1] - x_rpm_[i]);
    alpha = y_nm_[i] - beta * x_rpm_[i];
  }
  double u = larger_root(c, 2 * M / dt + b - K * beta * kappa, a - 2 * M * v0 / dt - K * alpha);
  if (!std::isfinite(u)) u = 0;  // not reached for a physical vehicle; the steps below still hold
  double v = std::clamp(2 * u - v0, 0.0, v1);
  return step_inside(v, 0.0, [&](double s) { return motor_can(v0, s, dt); });
}

// The brakes' boundary: the root of 2 M (u - v0) / dt + F(u) + T_brkMax / r = 0, one quadratic.
double TractionLimit::brake_bound(double v0, double dt) const {
  const double M = p_.mass_kg;
  const double u =
      larger_root(p_.road_load_c_n_per_mps2, 2 * M / dt + p_.road_load_b_n_per_mps,
                  p_.road_load_a_n - 2 * M * v0 / dt + p_.brake_torque_max_nm / p_.wheel_radius_m);
  const double v = std::clamp(std::isfinite(u) ? 2 * u - v0 : 0.0, 0.0, v0);
  return step_inside(v, v0, [&](double s) { return brakes_can(v0, s, dt); });
}

double TractionLimit::limit(double v0, double v1, double dt, LimitCounts& counts) const {
  const StepMotion m = step_motion(p_, v0, v1, dt);
  double v = v1;
  if (m.wheel_torque_nm > 0) {
    if (!motor_allows(m)) v = motor_bound(v0, v1, dt);
  } else if (-m.wheel_torque_nm > p_.brake_torque_max_nm) {  // bev_step's (1.6)
    v = std::max(v1, brake_bound(v0, dt));
  }
  if (v != v1) {
    ++counts.steps;
    counts.cut_mps += std::abs(v1 - v);
  }
  return v;
}

}  // namespace ecosim
