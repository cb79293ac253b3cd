#pragma once
// The SQL text of the views' statistics, written once: Wilson's score interval of a rate, the
// normal interval of a mean, and MPGe from a distance and an energy. Plain SQL (no user functions),
// so the views read the same in sqlite3 and Python. Each expression names `z`, the 95 % quantile,
// which the view's query has in scope from z_table_sql().
#include <string>
#include <string_view>

namespace ecosim {

// A common table `z` of one row, z = 1.959963984540054 (the two-sided 95 % normal quantile).
const std::string& z_table_sql();
// gamma, MPGe per (m / J): kMpgeGamma of util/mpge.hpp (spec section 5) as an SQL number.
const std::string& mpge_gamma_sql();

// A rate in % with its 95 % Wilson score interval: k of n trials (SQL expressions), 0 and 100
// exactly at k = 0 and k = n, all NULL for n = 0.
struct RateSql {
  std::string estimate, lo, hi;
};
RateSql wilson_sql(std::string_view k, std::string_view n);

// The sums of a mean with its normal interval, of a value per episode (cell_episodes x): `count`
// = count(value) (none when `count` is "n", cell_sums' count of episodes), `mean` = avg(value) and
// `mean`2 = avg(value * value).
std::string mean_sums_sql(std::string_view value, std::string_view mean, std::string_view count);
// The half width of that mean's 95 % normal interval, z s / sqrt(n), s the sample standard
// deviation (NULL for n = 1).
std::string normal_half_sql(std::string_view mean, std::string_view count);

// gamma * distance / energy.
std::string mpge_sql(std::string_view distance, std::string_view energy);

}  // namespace ecosim
