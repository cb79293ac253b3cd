#include "powertrain/lookup_table.hpp"

#include <gtest/gtest.h>

#include "util/errors.hpp"

namespace ecosim {
namespace {

TEST(Table1D, InterpolatesLinearlyAndHitsTheKnots) {
  const Table1D t(Eigen::Vector3d(0, 10, 20), Eigen::Vector3d(1, 3, 2), "t");
  EXPECT_DOUBLE_EQ(t(0).value, 1);
  EXPECT_DOUBLE_EQ(t(10).value, 3);
  EXPECT_DOUBLE_EQ(t(5).value, 2);
  EXPECT_DOUBLE_EQ(t(15).value, 2.5);
  EXPECT_DOUBLE_EQ(t(20).value, 2);
  EXPECT_FALSE(t(20).off_map);
}

TEST(Table1D, OffMapHoldsTheEdgeValueAndSaysSo) {
  const Table1D t(Eigen::Vector2d(0, 10), Eigen::Vector2d(1, 3), "t");
  EXPECT_DOUBLE_EQ(t(-1).value, 1);
  EXPECT_TRUE(t(-1).off_map);
  EXPECT_DOUBLE_EQ(t(11).value, 3);
  EXPECT_TRUE(t(11).off_map);
}

TEST(Table1D, RejectsBadAxes) {
  EXPECT_THROW(Table1D(Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0), "t"), InputError);
  EXPECT_THROW(Table1D(Eigen::Vector2d(2, 1), Eigen::Vector2d(0, 0), "t"), InputError);
  EXPECT_THROW(Table1D(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), "t"), InputError);
  EXPECT_THROW(Table1D(Eigen::Vector2d(0, 1), Eigen::Vector3d(0, 0, 0), "t"), InputError);
}

TEST(Table2D, InterpolatesBilinearly) {
  Eigen::Matrix2d v;
  v << 0, 10,  // x = 0: y = 0, 1
      20, 40;  // x = 2
  const Table2D t(Eigen::Vector2d(0, 2), Eigen::Vector2d(0, 1), v, "t");
  EXPECT_DOUBLE_EQ(t(0, 0).value, 0);
  EXPECT_DOUBLE_EQ(t(2, 1).value, 40);
  EXPECT_DOUBLE_EQ(t(1, 0.5).value, 17.5);  // mean of the four corners
  EXPECT_DOUBLE_EQ(t(1, 0).value, 10);
  EXPECT_DOUBLE_EQ(t(0, 0.5).value, 5);
  EXPECT_FALSE(t(1, 0.5).off_map);
  EXPECT_TRUE(t(3, 0.5).off_map);
  EXPECT_DOUBLE_EQ(t(3, 0.5).value, 30);
  EXPECT_TRUE(t(1, -2).off_map);
}

TEST(Table2D, RejectsAWrongShape) {
  EXPECT_THROW(
      Table2D(Eigen::Vector2d(0, 1), Eigen::Vector3d(0, 1, 2), Eigen::Matrix2d::Zero(), "t"),
      InputError);
}

TEST(MakeNonDecreasing, TakesTheRunningMaximum) {
  Eigen::VectorXd y(5);
  y << 1, 3, 2, 4, 3.5;
  EXPECT_EQ(make_non_decreasing(y), 2);
  EXPECT_EQ(y, (Eigen::VectorXd(5) << 1, 3, 3, 4, 4).finished());
}

}  // namespace
}  // namespace ecosim
