#pragma once
// One row of the cell_metrics view as C++ reads it: the fields the metric table
// (cell_metric_table.hpp) names. Rates in %, the halves of 95 % intervals; NaN where the view has
// NULL (undefined), 0 for a count the view has NULL (episodes stored before its columns).
#include <cstdint>
#include <string>

namespace ecosim {

struct CellMetrics {
  std::string policy, environment;
  int cars = 0;
  std::int64_t episodes_planned = 0, episodes = 0, ego_collisions = 0, ego_collisions_filtered = 0;
  double collision_rate_pct = 0, collision_rate_lo_pct = 0, collision_rate_hi_pct = 0;
  double collision_rate_filtered_pct = 0, collision_rate_filtered_lo_pct = 0,
         collision_rate_filtered_hi_pct = 0;
  double lane_changes = 0, lane_changes_half = 0;
  double mpge = 0, mpge_half = 0;              // over episodes with an MPGe
  double mpge_clean = 0, mpge_clean_half = 0;  // over those without an ego collision
  double mean_speed_mps = 0, mean_speed_half = 0;
  // Issue 30: steps whose command the traction limit cut (the ego's, the cars'), and vehicle-steps
  // that broke the energy balance (the ego's and the counted cars'); 0 for episodes stored before.
  std::int64_t limit_cut_steps = 0, cars_limit_cut_steps = 0, balance_violations = 0;
  // The share of the ego collisions that are merges (issue 34's example of a new metric); NaN
  // for a cell without ego collisions.
  std::int64_t ego_merge_collisions = 0;
  double merge_share_pct = 0, merge_share_lo_pct = 0, merge_share_hi_pct = 0;
};

}  // namespace ecosim
