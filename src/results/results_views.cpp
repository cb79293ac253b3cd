#include "results/results_views.hpp"

#include "results/cell_metric_table.hpp"
#include "results/sql_intervals.hpp"

namespace ecosim {
namespace {

constexpr const char* kCell = "c.campaign_id, c.position, c.policy, c.environment, c.cars";
constexpr const char* kNext = ",\n       ";

// The views over the campaigns (schema 4), from the metric table (cell_metric_table.hpp): per
// stored episode of a cell the columns the metrics need, per cell their counts, sums and means,
// and per cell with an episode the metrics with their 95 % intervals (Wilson for the rates, normal
// for the means). docs/results-schema.md and docs/evaluation.md define them. Needs SQLite's math
// functions (sqrt), which Debian's libsqlite3 has.
// A view per episode or per cell: the cell, `first` and each metric's `part`, over `from`.
std::string cell_view(const std::string& name, const std::string& first,
                      std::string (*part)(const CellMetric&), const std::string& from) {
  std::string s =
      "CREATE VIEW " + name + " AS\nSELECT " + kCell + ", c.episodes AS planned,\n       " + first;
  for (const CellMetric& m : cell_metric_table()) {
    const std::string columns = part(m);
    if (!columns.empty()) s += kNext + columns;
  }
  return s + "\n" + from;
}

std::string episode_columns(const CellMetric& m) { return m.episode_sql; }

std::string cell_episodes_sql() {
  return cell_view("cell_episodes", "e.episode", episode_columns,
                   "FROM campaign_cells c JOIN episodes e ON e.run_id = c.run_id AND e.episode < "
                   "c.episodes");
}

std::string cell_sums_sql() {
  return cell_view("cell_sums", "count(x.episode) AS n", cell_sums_columns,
                   "FROM campaign_cells c LEFT JOIN cell_episodes x\n"
                   "  ON x.campaign_id = c.campaign_id AND x.policy = c.policy AND x.environment = "
                   "c.environment\n AND x.cars = c.cars\n"
                   "GROUP BY c.campaign_id, c.policy, c.environment, c.cars");
}

std::string cell_metrics_sql() {
  std::string s = "CREATE VIEW cell_metrics AS\nWITH " + z_table_sql() +
                  "\nSELECT campaign_id, position, policy, environment, cars";
  for (const CellMetric& m : cell_metric_table()) {
    for (const MetricColumn& c : metric_columns(m)) s += kNext + c.sql + " AS " + c.name;
  }
  return s + "\nFROM cell_sums, z WHERE n > 0";
}

// SQL text of a string.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

// The metric table's names and labels, for the report (tools/report): per metric, the column of
// its estimate, its label and whether a check may bound it.
std::string cell_metric_labels_sql() {
  std::string rows;
  for (const CellMetric& m : cell_metric_table()) {
    const std::vector<MetricColumn> columns = metric_columns(m);
    const MetricColumn& estimate = columns[m.count_column.empty() ? 0 : 1];
    rows += std::string(rows.empty() ? "" : ",\n") + "  (" + quoted(m.name) + ", " +
            quoted(estimate.name) + ", " + quoted(m.label) + ", " + (m.checkable ? "1" : "0") + ")";
  }
  return "CREATE VIEW cell_metric_labels AS\nWITH t(metric, estimate_column, label, checkable) AS "
         "(VALUES\n" +
         rows + ")\nSELECT metric, estimate_column, label, checkable FROM t";
}

// The view over the runs (issue 21): per run with stored episodes, the average reward per step of
// its ego, sum(R) / sum(T) over the episodes (the objective of Algorithm 1 measured on a frozen
// policy; tools/policy-reward.sh), with the delta-method 95 % half-width of that ratio estimator
// over episodes, var = sum((R_i - r T_i)^2) / (n - 1) / (n mean(T)^2) (NULL for a single episode),
// and the ego collisions with their Wilson 95 % interval (as cell_metrics gives a cell's), the
// mean lane changes and speed per episode.
std::string run_rewards_sql() {
  const RateSql rate = wilson_sql("r.k", "r.n");
  return "CREATE VIEW run_rewards AS\nWITH " + z_table_sql() +
         ",\n"
         "r AS (SELECT run_id, min(policy) AS policy, count(*) AS n, sum(steps) AS t,\n"
         "             sum(reward_r) AS total, sum(collision_step IS NOT NULL) AS k,\n"
         "             avg(ego_lane_changes) AS lc, avg(mean_speed_mps) AS v\n"
         "      FROM episodes GROUP BY run_id)\n"
         "SELECT r.run_id, r.policy, r.n AS episodes, r.t AS steps, r.total AS reward_total,\n"
         "       r.total / r.t AS reward_per_step,\n"
         "       CASE WHEN r.n > 1 AND r.t > 0 THEN z * sqrt(\n"
         "         sum((e.reward_r - r.total / r.t * e.steps) * (e.reward_r - r.total / r.t * "
         "e.steps))\n"
         "         / (r.n - 1) / (1.0 * r.t * r.t / r.n)) END AS reward_per_step_half,\n"
         "       r.k AS ego_collisions, " +
         rate.estimate + " AS collision_rate_pct,\n       " + rate.lo +
         " AS collision_rate_lo_pct,\n       " + rate.hi +
         " AS collision_rate_hi_pct,\n"
         "       r.lc AS lane_changes, r.v AS mean_speed_mps\n"
         "FROM r JOIN episodes e ON e.run_id = r.run_id, z\n"
         "GROUP BY r.run_id";
}

// The fleet's energy per campaign cell and group (schema 7, issue 23): the episodes with fleet
// rows, their total distance and energy, the MPGe of the totals and its delta-method 95 %
// half-width over episodes, z gamma sqrt(sum((d_i - r e_i)^2) / (n - 1) / n) / mean(e), r the
// ratio of the totals (as run_rewards' reward per step).
std::string cell_fleet_sql() {
  return "CREATE VIEW cell_fleet AS\nWITH " + z_table_sql() +
         ",\n"
         "f AS (SELECT " +
         kCell +
         ", f.fleet,\n"
         "             f.distance_m AS d, f.energy_j AS e\n"
         "      FROM campaign_cells c JOIN fleet_energy f ON f.run_id = c.run_id AND f.episode < "
         "c.episodes),\n"
         "s AS (SELECT campaign_id, min(position) AS position, policy, environment, cars, fleet,\n"
         "             count(*) AS n, sum(d) AS dist, sum(e) AS energy\n"
         "      FROM f GROUP BY campaign_id, policy, environment, cars, fleet)\n"
         "SELECT s.campaign_id, s.position, s.policy, s.environment, s.cars, s.fleet, s.n AS "
         "episodes,\n"
         "       s.dist AS distance_m, s.energy AS energy_j,\n"
         "       CASE WHEN s.energy > 0 THEN " +
         mpge_sql("s.dist", "s.energy") +
         " END AS mpge,\n"
         "       CASE WHEN s.energy > 0 AND s.n > 1 THEN z.z * " +
         mpge_gamma_sql() +
         " * sqrt(\n"
         "         sum((f.d - s.dist / s.energy * f.e) * (f.d - s.dist / s.energy * f.e)) / (s.n "
         "- 1) / s.n)\n"
         "         / (s.energy / s.n) END AS mpge_half\n"
         "FROM s JOIN f ON f.campaign_id = s.campaign_id AND f.policy = s.policy\n"
         "             AND f.environment = s.environment AND f.cars = s.cars AND f.fleet = "
         "s.fleet, z\n"
         "GROUP BY s.campaign_id, s.policy, s.environment, s.cars, s.fleet";
}

}  // namespace

const std::vector<ResultsView>& results_views() {
  static const std::vector<ResultsView> views = {
      {"cell_episodes", cell_episodes_sql()}, {"cell_sums", cell_sums_sql()},
      {"cell_metrics", cell_metrics_sql()},   {"cell_metric_labels", cell_metric_labels_sql()},
      {"run_rewards", run_rewards_sql()},     {"cell_fleet", cell_fleet_sql()}};
  return views;
}

}  // namespace ecosim
