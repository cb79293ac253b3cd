#pragma once
// Map (look-up table) value classes for the powertrain: 1-D and 2-D tables over strictly
// increasing axes, with linear / bilinear interpolation. Outside its axes a table holds its edge
// value and reports the lookup as off-map so the caller can count it; it never returns NaN.
#include <Eigen/Core>
#include <string>

namespace ecosim {

struct Lookup {
  double value;
  bool off_map;
};

// How to find a query's cell on an axis: on an axis of equal steps (the shipped maps: every 250
// rpm, every 20 N m) a first guess from the step, moved to the right cell by comparisons, so that
// the cell is the one a binary search finds; else the binary search (issue 31).
struct AxisIndex {
  double first = 0, inv_step = 0;
  bool uniform = false;
};

class Table1D {
 public:
  Table1D() = default;
  // Throws InputError naming `name` unless x is strictly increasing, sizes match, there are at
  // least two points, and every value is finite.
  Table1D(Eigen::VectorXd x, Eigen::VectorXd y, std::string name);

  Lookup operator()(double x) const;

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& y() const { return y_; }
  const std::string& name() const { return name_; }

 private:
  Eigen::VectorXd x_, y_;
  AxisIndex ix_;
  std::string name_;
};

class Table2D {
 public:
  Table2D() = default;
  // values(i, j) is the value at (x(i), y(j)). Same validation as Table1D on both axes.
  Table2D(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::MatrixXd values, std::string name);

  Lookup operator()(double x, double y) const;

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& y() const { return y_; }
  const Eigen::MatrixXd& values() const { return v_; }
  const std::string& name() const { return name_; }

 private:
  Eigen::VectorXd x_, y_;
  AxisIndex ix_, iy_;
  Eigen::MatrixXd v_;
  std::string name_;
};

// Running maximum of y, so that a measured curve with small dips (the OCV datasheet above 90 %
// SOC) becomes non-decreasing. Returns the number of points changed.
int make_non_decreasing(Eigen::VectorXd& y);

}  // namespace ecosim
