#include "results/sql_intervals.hpp"

#include <cstdio>

#include "util/mpge.hpp"

namespace ecosim {
namespace {

// Wilson's bound, (p + z^2 / 2n -+ z sqrt(p (1 - p) / n + z^2 / 4n^2)) / (1 + z^2 / n), in %.
std::string wilson_bound(std::string_view k, std::string_view n, std::string_view sign) {
  const std::string ns(n);
  const std::string p = "1.0 * " + std::string(k) + " / " + ns;
  return "100.0 * ((" + p + " + z * z / (2 * " + ns + ")) " + std::string(sign) + " z * sqrt((" +
         p + ") * (1 - " + p + ") / " + ns + " + z * z / (4.0 * " + ns + " * " + ns +
         "))) / (1 + z * z / " + ns + ")";
}

}  // namespace

const std::string& z_table_sql() {
  static const std::string s = "z AS (SELECT 1.959963984540054 AS z)";
  return s;
}

const std::string& mpge_gamma_sql() {
  static const std::string s = [] {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", kMpgeGamma);  // read back by SQLite as the same double
    return std::string(b);
  }();
  return s;
}

RateSql wilson_sql(std::string_view k, std::string_view n) {
  const std::string ks(k), ns(n);
  const std::string none = "CASE WHEN " + ns + " = 0 THEN NULL ";
  return {
      "100.0 * " + ks + " / " + ns,
      none + "WHEN " + ks + " = 0 THEN 0.0 ELSE " + wilson_bound(k, n, "-") + " END",
      none + "WHEN " + ks + " = " + ns + " THEN 100.0 ELSE " + wilson_bound(k, n, "+") + " END"};
}

std::string mean_sums_sql(std::string_view value, std::string_view mean, std::string_view count) {
  const std::string v(value), m(mean), c(count);
  return (c == "n" ? "" : "count(" + v + ") AS " + c + ", ") + "avg(" + v + ") AS " + m + ", avg(" +
         v + " * " + v + ") AS " + m + "2";
}

std::string normal_half_sql(std::string_view mean, std::string_view count) {
  const std::string m(mean);
  return "z * sqrt(max(" + m + "2 - " + m + " * " + m + ", 0) / (" + std::string(count) + " - 1))";
}

std::string mpge_sql(std::string_view distance, std::string_view energy) {
  return mpge_gamma_sql() + " * " + std::string(distance) + " / " + std::string(energy);
}

}  // namespace ecosim
