#include "powertrain/map_loading.hpp"

#include <vector>

#include "util/errors.hpp"
#include "util/number_text.hpp"

namespace ecosim {
Table1D table1d_from_csv(const CsvTable& csv, const std::string& x_column,
                         const std::string& y_column) {
  const auto cx = csv.column(x_column);
  const auto cy = csv.column(y_column);
  const auto n = static_cast<Eigen::Index>(csv.rows());
  Eigen::VectorXd x(n), y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto r = static_cast<std::size_t>(i);
    x[i] = csv.at(r, cx);
    y[i] = csv.at(r, cy);
    if (i > 0 && !(x[i] > x[i - 1])) {
      throw InputError(csv.where(r) + ": column '" + x_column +
                       "': expected strictly increasing values, found " + number_text(x[i - 1]) +
                       " then " + number_text(x[i]));
    }
  }
  if (n < 2) throw InputError(csv.source() + ": expected at least 2 data rows, found 1");
  return Table1D(std::move(x), std::move(y), csv.source());
}

Table2D table2d_from_csv(const CsvTable& csv, const std::string& x_column,
                         const std::string& y_column, const std::string& value_column) {
  const auto cx = csv.column(x_column);
  const auto cy = csv.column(y_column);
  const auto cv = csv.column(value_column);
  // The y axis is the run of y values under the first x.
  std::vector<double> ys;
  const double x0 = csv.at(0, cx);
  for (std::size_t r = 0; r < csv.rows() && csv.at(r, cx) == x0; ++r) {
    if (!ys.empty() && !(csv.at(r, cy) > ys.back())) {
      throw InputError(csv.where(r) + ": column '" + y_column +
                       "': expected strictly increasing values within x = " + number_text(x0) +
                       ", found " + number_text(ys.back()) + " then " + number_text(csv.at(r, cy)));
    }
    ys.push_back(csv.at(r, cy));
  }
  const std::size_t ny = ys.size();
  if (csv.rows() % ny != 0) {
    throw InputError(csv.source() + ": expected a full grid of " + std::to_string(ny) + " " +
                     y_column + " values per " + x_column + ", found " +
                     std::to_string(csv.rows()) + " rows (not a multiple of " + std::to_string(ny) +
                     ")");
  }
  const std::size_t nx = csv.rows() / ny;
  Eigen::VectorXd xa(static_cast<Eigen::Index>(nx)), ya(static_cast<Eigen::Index>(ny));
  Eigen::MatrixXd v(static_cast<Eigen::Index>(nx), static_cast<Eigen::Index>(ny));
  for (std::size_t j = 0; j < ny; ++j) ya[static_cast<Eigen::Index>(j)] = ys[j];
  for (std::size_t i = 0; i < nx; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    xa[ii] = csv.at(i * ny, cx);
    if (i > 0 && !(xa[ii] > xa[ii - 1])) {
      throw InputError(csv.where(i * ny) + ": column '" + x_column +
                       "': expected strictly increasing values, found " + number_text(xa[ii - 1]) +
                       " then " + number_text(xa[ii]));
    }
    for (std::size_t j = 0; j < ny; ++j) {
      const std::size_t r = i * ny + j;
      if (csv.at(r, cx) != xa[ii] || csv.at(r, cy) != ys[j]) {
        throw InputError(csv.where(r) + ": expected the grid point (" + x_column + " " +
                         number_text(xa[ii]) + ", " + y_column + " " + number_text(ys[j]) +
                         "), found (" + number_text(csv.at(r, cx)) + ", " +
                         number_text(csv.at(r, cy)) + ")");
      }
      v(ii, static_cast<Eigen::Index>(j)) = csv.at(r, cv);
    }
  }
  return Table2D(std::move(xa), std::move(ya), std::move(v), csv.source());
}

}  // namespace ecosim
