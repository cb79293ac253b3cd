#include "powertrain/lookup_table.hpp"

#include <algorithm>
#include <cmath>

#include "util/errors.hpp"

namespace ecosim {
namespace {

void check_axis(const Eigen::VectorXd& axis, const std::string& name, const char* which) {
  if (axis.size() < 2) {
    throw InputError(name + ": " + which + " axis: expected at least 2 points, found " +
                     std::to_string(axis.size()));
  }
  for (Eigen::Index i = 0; i < axis.size(); ++i) {
    if (!std::isfinite(axis[i])) {
      throw InputError(name + ": " + which + " axis point " + std::to_string(i) +
                       ": expected a finite number");
    }
    if (i > 0 && !(axis[i] > axis[i - 1])) {
      throw InputError(name + ": " + which + " axis: expected strictly increasing values, found " +
                       std::to_string(axis[i - 1]) + " then " + std::to_string(axis[i]) +
                       " at point " + std::to_string(i));
    }
  }
}

// Index i of the cell [axis(i), axis(i+1)] holding q (clamped to the first / last cell) and the
// fraction of the way through it, clamped to [0, 1].
struct Cell {
  Eigen::Index i;
  double f;
  bool off;
};

AxisIndex index_axis(const Eigen::VectorXd& axis) {
  AxisIndex ix;
  const Eigen::Index n = axis.size();
  const double step = (axis[n - 1] - axis[0]) / static_cast<double>(n - 1);
  for (Eigen::Index i = 1; i < n; ++i) {
    if (std::abs(axis[i] - axis[i - 1] - step) > 1e-9 * std::abs(step)) return ix;
  }
  ix.first = axis[0];
  ix.inv_step = 1.0 / step;
  ix.uniform = std::isfinite(ix.inv_step);
  return ix;
}

Cell locate(const Eigen::VectorXd& axis, const AxisIndex& ix, double q) {
  const Eigen::Index n = axis.size();
  const double* b = axis.data();
  if (q <= b[0]) return {0, 0.0, q < b[0]};
  if (q >= b[n - 1]) return {n - 2, 1.0, q > b[n - 1]};
  if (std::isnan(q)) return {0, 0.0, true};  // no cell: the first edge, off the map
  Eigen::Index hi;                           // the first point > q, in [1, n-1]
  if (ix.uniform) {
    hi = std::clamp<Eigen::Index>(static_cast<Eigen::Index>((q - ix.first) * ix.inv_step) + 1, 1,
                                  n - 1);
    while (hi > 1 && b[hi - 1] > q) --hi;
    while (hi < n - 1 && b[hi] <= q) ++hi;
  } else {
    hi = std::upper_bound(b, b + n, q) - b;
  }
  const Eigen::Index i = hi - 1;
  return {i, (q - b[i]) / (b[hi] - b[i]), false};
}

}  // namespace

Table1D::Table1D(Eigen::VectorXd x, Eigen::VectorXd y, std::string name)
    : x_(std::move(x)), y_(std::move(y)), name_(std::move(name)) {
  check_axis(x_, name_, "x");
  if (y_.size() != x_.size()) {
    throw InputError(name_ + ": expected " + std::to_string(x_.size()) + " values, found " +
                     std::to_string(y_.size()));
  }
  if (!y_.allFinite()) throw InputError(name_ + ": expected finite values");
  ix_ = index_axis(x_);
}

Lookup Table1D::operator()(double q) const {
  const Cell c = locate(x_, ix_, q);
  return {y_[c.i] + c.f * (y_[c.i + 1] - y_[c.i]), c.off};
}

Table2D::Table2D(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::MatrixXd values, std::string name)
    : x_(std::move(x)), y_(std::move(y)), v_(std::move(values)), name_(std::move(name)) {
  check_axis(x_, name_, "x");
  check_axis(y_, name_, "y");
  if (v_.rows() != x_.size() || v_.cols() != y_.size()) {
    throw InputError(name_ + ": expected a " + std::to_string(x_.size()) + " x " +
                     std::to_string(y_.size()) + " grid, found " + std::to_string(v_.rows()) +
                     " x " + std::to_string(v_.cols()));
  }
  if (!v_.allFinite()) throw InputError(name_ + ": expected finite values");
  ix_ = index_axis(x_);
  iy_ = index_axis(y_);
}

Lookup Table2D::operator()(double qx, double qy) const {
  const Cell cx = locate(x_, ix_, qx);
  const Cell cy = locate(y_, iy_, qy);
  const double v00 = v_(cx.i, cy.i), v01 = v_(cx.i, cy.i + 1);
  const double v10 = v_(cx.i + 1, cy.i), v11 = v_(cx.i + 1, cy.i + 1);
  const double lo = v00 + cy.f * (v01 - v00);
  const double hi = v10 + cy.f * (v11 - v10);
  return {lo + cx.f * (hi - lo), cx.off || cy.off};
}

int make_non_decreasing(Eigen::VectorXd& y) {
  int changed = 0;
  for (Eigen::Index i = 1; i < y.size(); ++i) {
    if (y[i] < y[i - 1]) {
      y[i] = y[i - 1];
      ++changed;
    }
  }
  return changed;
}

}  // namespace ecosim
