#pragma once
// The campaign rows of `ecosim eval` (campaigns, campaign_cells) and the per-cell metrics of the
// cell_metrics view (docs/results-schema.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "results/sqlite_db.hpp"

namespace ecosim {

struct CampaignRow {
  std::string name, campaign_key, file, file_text, command_line;
  int episodes_per_cell = 0;
  std::string started_at;
};

// Finds the campaign with this key (updating its file text, command line and episodes per cell)
// or inserts it; returns its id.
std::int64_t open_campaign(SqliteDb& db, const CampaignRow& row);
// Records (or re-records) which run is the cell (policy, environment, n_c) of the campaign.
void record_campaign_cell(SqliteDb& db, std::int64_t campaign_id, int position,
                          const std::string& policy, const std::string& environment, int cars,
                          std::int64_t run_id, int episodes);
void set_campaign_finished(SqliteDb& db, std::int64_t campaign_id,
                           const std::optional<std::string>& finished_at);
// Episodes stored so far in all cells of the campaign (those below each cell's episode count),
// each once also where two cells are one run.
std::int64_t campaign_episodes_stored(SqliteDb& db, std::int64_t campaign_id);

// One row of cell_metrics: rates in %, the halves of 95 % intervals (NaN when undefined).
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
};

// The cells with at least one stored episode, in campaign order.
std::vector<CellMetrics> read_cell_metrics(SqliteDb& db, std::int64_t campaign_id);

}  // namespace ecosim
