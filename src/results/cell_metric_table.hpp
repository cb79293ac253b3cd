#pragma once
// The metric table: every metric of a campaign cell declared once, with the SQL that makes it
// (the cell_episodes and cell_sums columns it needs, its expression over them), the CellMetrics
// fields it is read into, whether a campaign check may bound it, its label in reports and its
// meaning in docs/results-schema.md. The campaign views (results_views.hpp), read_cell_metrics,
// the campaign checks (eval/gates.hpp) and the documented table all come from it.
#include <string>
#include <string_view>
#include <vector>

#include "results/cell_metrics.hpp"

namespace ecosim {

enum class MetricForm {
  Value,  // one column, `name` = `sql`
  Rate,   // name_pct, name_lo_pct, name_hi_pct: `sql` successes of `of` trials, Wilson's interval
  Mean,   // `column` = the mean `sql` of `averaged` over `of`, name_half: its normal interval
};

struct CellMetric {
  std::string name{};  // a Value's column; the check's name (`checks[].metric`) if `checkable`
  MetricForm form = MetricForm::Value;
  std::string episode_sql{};  // columns it adds to cell_episodes (of campaign_cells c, episodes e)
  std::string sums_sql{};  // columns it adds to cell_sums (of cell_episodes x); a Mean's: its own
  std::string sql{};       // over cell_sums: a Value's column, a Rate's successes, a Mean's mean
  std::string of{};        // a Rate's trials, a Mean's count
  std::string averaged{};  // a Mean's value per episode (of cell_episodes x)
  std::string column{};    // a Mean's column (default: name)
  std::string count_column{};  // a column before a Rate's (its successes) or a Mean's (its count)
  std::int64_t CellMetrics::*count = nullptr;  // read from a Value or from count_column
  double CellMetrics::*value = nullptr;        // read from a Value, a Rate's or a Mean's estimate
  double CellMetrics::*lo = nullptr;           // a Rate's interval
  double CellMetrics::*hi = nullptr;
  double CellMetrics::*half = nullptr;  // a Mean's half width
  bool checkable = false;               // a Rate or a Mean a campaign check may bound
  std::string label{};                  // in reports, with its unit
  std::string meaning{};                // in the documented table
};

// In the order of cell_metrics' columns.
const std::vector<CellMetric>& cell_metric_table();
// The metric a check names, or nullptr.
const CellMetric* checkable_metric(std::string_view name);
std::vector<std::string> checkable_metric_names();

// One column of cell_metrics: its name, its SQL over cell_sums, and the field it is read into.
struct MetricColumn {
  std::string name, sql;
  std::int64_t CellMetrics::*count = nullptr;
  double CellMetrics::*real = nullptr;
};
std::vector<MetricColumn> metric_columns(const CellMetric& m);
// The columns it adds to cell_sums: its sums_sql and a Mean's sums (sql_intervals.hpp).
std::string cell_sums_columns(const CellMetric& m);

// The table of docs/results-schema.md: a row per metric, its columns and its meaning.
std::string cell_metrics_docs_table();

}  // namespace ecosim
