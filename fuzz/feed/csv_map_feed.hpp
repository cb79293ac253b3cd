#pragma once
// Feeds bytes to the CSV reader (src/util/csv_table) and the map builders on it
// (src/powertrain/map_loading): the first two columns as a 1-D map, the first three as a 2-D map in
// long format, each then looked up. Shared by fuzz/csv_map_fuzz.cpp and the regression test.
#include <string>
#include <string_view>

#include "powertrain/map_loading.hpp"
#include "util/csv_table.hpp"
#include "util/errors.hpp"

namespace ecosim::fuzz {

// Lookups inside, between and outside the axes of a map.
template <typename Axis>
void probe_points(const Axis& axis, auto&& lookup) {
  const auto n = axis.size();
  lookup(axis[0] - 1.0);
  lookup(axis[n - 1] + 1.0);
  lookup(0.5 * (axis[0] + axis[n - 1]));
}

// True if the CSV parsed; a map that fails to build (ecosim::Error) is a rejection, anything else
// escapes and is a finding.
inline bool feed_csv_map(std::string_view bytes) {
  CsvTable csv;
  try {
    csv = CsvTable::parse(std::string(bytes), "fuzz.csv");
  } catch (const Error&) {
    return false;
  }
  const auto& h = csv.header();
  if (h.size() >= 2) {
    try {
      Table1D t = table1d_from_csv(csv, h[0], h[1]);
      probe_points(t.x(), [&](double x) { (void)t(x); });
      Eigen::VectorXd y = t.y();
      (void)make_non_decreasing(y);
    } catch (const Error&) {
    }
  }
  if (h.size() >= 3) {
    try {
      const Table2D t = table2d_from_csv(csv, h[0], h[1], h[2]);
      probe_points(t.x(), [&](double x) { probe_points(t.y(), [&](double y) { (void)t(x, y); }); });
    } catch (const Error&) {
    }
  }
  return true;
}

}  // namespace ecosim::fuzz
