#pragma once
// The campaign rows of `ecosim eval` (campaigns, campaign_cells) and the per-cell metrics of the
// cell_metrics view (docs/results-schema.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "results/cell_metrics.hpp"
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

// The cells with at least one stored episode, in campaign order: every column the metric table
// reads into a field (cell_metric_table.hpp).
std::vector<CellMetrics> read_cell_metrics(SqliteDb& db, std::int64_t campaign_id);

}  // namespace ecosim
