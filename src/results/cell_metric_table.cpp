#include "results/cell_metric_table.hpp"

#include "results/sql_intervals.hpp"

namespace ecosim {
namespace {

using C = CellMetrics;

std::vector<CellMetric> make_table() {
  using enum MetricForm;
  return {
      {.name = "episodes_planned",
       .sql = "planned",
       .count = &C::episodes_planned,
       .label = "episodes planned",
       .meaning = "episodes asked for"},
      {.name = "episodes",
       .sql = "n",
       .count = &C::episodes,
       .label = "episodes",
       .meaning = "episodes stored"},
      {.name = "ego_collisions",
       .episode_sql = "e.collision_step IS NOT NULL AS hit",
       .sums_sql = "coalesce(sum(x.hit), 0) AS k",
       .sql = "k",
       .count = &C::ego_collisions,
       .label = "ego collisions",
       .meaning = "episodes with an ego collision"},
      {.name = "ego_collisions_filtered",
       .episode_sql = "(e.collision_step IS NOT NULL AND NOT EXISTS (\n"
                      "          SELECT 1 FROM collisions k\n"
                      "          WHERE k.run_id = e.run_id AND k.episode = e.episode AND "
                      "k.vehicle_a = 0\n"
                      "            AND k.problem_scenario IN ('outer_lanes_into_middle', "
                      "'overtake_cut'))) AS hit_filtered",
       .sums_sql = "coalesce(sum(x.hit_filtered), 0) AS kf",
       .sql = "kf",
       .count = &C::ego_collisions_filtered,
       .label = "ego collisions w/ filter",
       .meaning = "episodes with an ego collision none of whose rows in `collisions` is "
                  "`outer_lanes_into_middle` or `overtake_cut` (not in a problem scenario)"},
      {.name = "collision_rate",
       .form = Rate,
       .sql = "k",
       .of = "n",
       .value = &C::collision_rate_pct,
       .lo = &C::collision_rate_lo_pct,
       .hi = &C::collision_rate_hi_pct,
       .checkable = true,
       .label = "collision rate (%)",
       .meaning = "% of episodes with an ego collision, and its 95 % Wilson score interval "
                  "(z = 1.96; 0 and 100 exactly at 0 and n collisions)"},
      {.name = "collision_rate_filtered",
       .form = Rate,
       .sql = "kf",
       .of = "n",
       .value = &C::collision_rate_filtered_pct,
       .lo = &C::collision_rate_filtered_lo_pct,
       .hi = &C::collision_rate_filtered_hi_pct,
       .checkable = true,
       .label = "collision rate w/ filter (%)",
       .meaning = "the same \"w/ filter\" (the denominator stays all episodes)"},
      {.name = "lane_changes",
       .form = Mean,
       .episode_sql = "e.ego_lane_changes AS lane_changes",
       .sql = "lc",
       .of = "n",
       .averaged = "x.lane_changes",
       .value = &C::lane_changes,
       .half = &C::lane_changes_half,
       .checkable = true,
       .label = "lane changes per episode",
       .meaning = "mean ego lane changes per episode and the half width of its 95 % interval, "
                  "1.96 s / sqrt(n) with the sample standard deviation s (NULL for n = 1)"},
      {.name = "mpge",
       .form = Mean,
       .episode_sql = "e.mpge",
       .sql = "m",
       .of = "nm",
       .averaged = "x.mpge",
       .count_column = "mpge_episodes",
       .value = &C::mpge,
       .half = &C::mpge_half,
       .checkable = true,
       .label = "MPGe",
       .meaning = "over the episodes with an MPGe (non-NULL)"},
      {.name = "mpge_clean",
       .form = Mean,
       .sql = "mc",
       .of = "nmc",
       .averaged = "CASE WHEN NOT x.hit THEN x.mpge END",
       .count_column = "mpge_clean_episodes",
       .value = &C::mpge_clean,
       .half = &C::mpge_clean_half,
       .label = "MPGe without ego collisions",
       .meaning = "over those without an ego collision"},
      {.name = "mean_speed",
       .form = Mean,
       .episode_sql = "e.mean_speed_mps AS speed",
       .sql = "v",
       .of = "n",
       .averaged = "x.speed",
       .column = "mean_speed_mps",
       .value = &C::mean_speed_mps,
       .half = &C::mean_speed_half,
       .checkable = true,
       .label = "mean speed (m/s)",
       .meaning = "mean of the episodes' mean speeds"},
      {.name = "mpge_undefined_episodes",
       .sql = "n - nm",
       .label = "episodes with an undefined MPGe",
       .meaning = "episodes whose MPGe is undefined (E_batt <= 0), left out of `mpge`"},
      {.name = "mpge_total",
       .episode_sql = "e.distance_m AS distance, e.energy_j AS energy",
       .sums_sql = "sum(x.distance) AS dist, sum(x.energy) AS energy",
       .sql = "CASE WHEN energy > 0 THEN " + mpge_sql("dist", "energy") + " END",
       .label = "MPGe of the totals",
       .meaning = "gamma * sum(distance_m) / sum(energy_j) over the cell's episodes; NULL when "
                  "the sum of energy is not positive"},
      {.name = "mpge_ke_corrected",
       .episode_sql = "e.energy_j - e.kinetic_energy_change_j AS energy_ke",
       .sums_sql = "sum(x.energy_ke) AS energy_ke, count(x.energy_ke) AS n_ke",
       .sql = "CASE WHEN n_ke = n AND energy_ke > 0 THEN " + mpge_sql("dist", "energy_ke") + " END",
       .label = "MPGe of the totals, kinetic energy corrected",
       .meaning = "gamma * sum(distance_m) / sum(energy_j - kinetic_energy_change_j); NULL when "
                  "that sum is not positive or an episode has no kinetic_energy_change_j "
                  "(`docs/evaluation.md`)"},
      {.name = "addon_aborts",
       .episode_sql = "e.ego_addon_aborts AS aborts",
       .sums_sql = "sum(x.aborts) AS aborts",
       .sql = "aborts",
       .label = "add-on aborts",
       .meaning = "the cell's `ego_addon_aborts`, summed over its episodes (NULL when none of "
                  "them has the column)"},
      {.name = "limit_cut_steps",
       .episode_sql = "e.limit_cut_steps AS cut_steps",
       .sums_sql = "sum(x.cut_steps) AS cut_steps",
       .sql = "cut_steps",
       .count = &C::limit_cut_steps,
       .label = "ego steps cut by the traction limit",
       .meaning = "the cell's ego steps cut by the traction limit, summed (NULL when no episode "
                  "has the column)"},
      {.name = "cars_limit_cut_steps",
       .episode_sql = "e.cars_limit_cut_steps AS cars_cut_steps",
       .sums_sql = "sum(x.cars_cut_steps) AS cars_cut_steps",
       .sql = "cars_cut_steps",
       .count = &C::cars_limit_cut_steps,
       .label = "car steps cut by the traction limit",
       .meaning = "the same for the cars"},
      {.name = "balance_violations",
       .episode_sql = "e.balance_violations + coalesce(e.cars_balance_violations, 0) AS "
                      "violations",
       .sums_sql = "sum(x.violations) AS violations",
       .sql = "violations",
       .count = &C::balance_violations,
       .label = "energy balance violations",
       .meaning = "the cell's violating vehicle-steps, the ego's and the cars', summed; `ecosim "
                  "eval --check` fails on any (the gate `energy_balance`)"},
      {.name = "merge_share",
       .form = Rate,
       .episode_sql = "e.collision_kind = 'merge' AS hit_merge",
       .sums_sql = "coalesce(sum(x.hit_merge), 0) AS km",
       .sql = "km",
       .of = "k",
       .count_column = "ego_merge_collisions",
       .count = &C::ego_merge_collisions,
       .value = &C::merge_share_pct,
       .lo = &C::merge_share_lo_pct,
       .hi = &C::merge_share_hi_pct,
       .checkable = true,
       .label = "merges (% of ego collisions)",
       .meaning = "the episodes whose ego collision is a merge (`episodes.collision_kind`), and "
                  "their % of the ego collisions with its Wilson interval (NULL without ego "
                  "collisions)"},
  };
}

}  // namespace

const std::vector<CellMetric>& cell_metric_table() {
  static const std::vector<CellMetric> table = make_table();
  return table;
}

const CellMetric* checkable_metric(std::string_view name) {
  for (const CellMetric& m : cell_metric_table()) {
    if (m.checkable && m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::string> checkable_metric_names() {
  std::vector<std::string> out;
  for (const CellMetric& m : cell_metric_table()) {
    if (m.checkable) out.push_back(m.name);
  }
  return out;
}

std::vector<MetricColumn> metric_columns(const CellMetric& m) {
  std::vector<MetricColumn> out;
  switch (m.form) {
    case MetricForm::Value:
      out.push_back({m.name, m.sql, m.count, m.value});
      break;
    case MetricForm::Rate: {
      if (!m.count_column.empty()) out.push_back({m.count_column, m.sql, m.count, nullptr});
      const RateSql r = wilson_sql(m.sql, m.of);
      out.push_back({m.name + "_pct", r.estimate, nullptr, m.value});
      out.push_back({m.name + "_lo_pct", r.lo, nullptr, m.lo});
      out.push_back({m.name + "_hi_pct", r.hi, nullptr, m.hi});
      break;
    }
    case MetricForm::Mean:
      if (!m.count_column.empty()) out.push_back({m.count_column, m.of, m.count, nullptr});
      out.push_back({m.column.empty() ? m.name : m.column, m.sql, nullptr, m.value});
      out.push_back({m.name + "_half", normal_half_sql(m.sql, m.of), nullptr, m.half});
      break;
  }
  return out;
}

std::string cell_sums_columns(const CellMetric& m) {
  if (m.form != MetricForm::Mean) return m.sums_sql;
  const std::string mean = mean_sums_sql(m.averaged, m.sql, m.of);
  return m.sums_sql.empty() ? mean : m.sums_sql + ", " + mean;
}

std::string cell_metrics_docs_table() {
  std::string t =
      "| column | meaning |\n|---|---|\n"
      "| campaign_id, position, policy, environment, cars | the cell |\n";
  for (const CellMetric& m : cell_metric_table()) {
    std::string names;
    for (const MetricColumn& c : metric_columns(m)) names += (names.empty() ? "" : ", ") + c.name;
    t += "| " + names + " | " + m.meaning + " |\n";
  }
  return t;
}

}  // namespace ecosim
