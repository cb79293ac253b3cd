#include "results/campaign_records.hpp"

#include <limits>

#include "results/cell_metric_table.hpp"

namespace ecosim {
namespace {

double column_or_nan(SqliteStatement& q, int i) {
  return q.column_is_null(i) ? std::numeric_limits<double>::quiet_NaN() : q.column_double(i);
}

}  // namespace

std::int64_t open_campaign(SqliteDb& db, const CampaignRow& r) {
  SqliteTransaction tx(db);
  SqliteStatement find(db, "SELECT campaign_id FROM campaigns WHERE campaign_key = ?1");
  find.bind(1, r.campaign_key);
  std::int64_t id = 0;
  if (find.step()) {
    id = find.column_int(0);
    SqliteStatement up(db,
                       "UPDATE campaigns SET name = ?2, file = ?3, file_text = ?4, "
                       "command_line = ?5, episodes_per_cell = ?6 WHERE campaign_id = ?1");
    auto b = up.binder();
    b << id << r.name << r.file << r.file_text << r.command_line << r.episodes_per_cell;
    up.run();
  } else {
    SqliteStatement ins(db,
                        "INSERT INTO campaigns (name, campaign_key, file, file_text, command_line, "
                        "episodes_per_cell, started_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    auto b = ins.binder();
    b << r.name << r.campaign_key << r.file << r.file_text << r.command_line << r.episodes_per_cell
      << r.started_at;
    ins.run();
    id = db.last_insert_rowid();
  }
  tx.commit();
  return id;
}

void record_campaign_cell(SqliteDb& db, std::int64_t campaign_id, int position,
                          const std::string& policy, const std::string& environment, int cars,
                          std::int64_t run_id, int episodes) {
  SqliteStatement q(db,
                    "INSERT OR REPLACE INTO campaign_cells (campaign_id, position, policy, "
                    "environment, cars, run_id, episodes) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  auto b = q.binder();
  b << campaign_id << position << policy << environment << cars << run_id << episodes;
  q.run();
}

void set_campaign_finished(SqliteDb& db, std::int64_t campaign_id,
                           const std::optional<std::string>& finished_at) {
  SqliteStatement q(db, "UPDATE campaigns SET finished_at = ?2 WHERE campaign_id = ?1");
  q.bind(1, campaign_id).bind(2, finished_at);
  q.run();
}

std::int64_t campaign_episodes_stored(SqliteDb& db, std::int64_t campaign_id) {
  // DISTINCT: two cells of a campaign may be one run (the same policy under two names).
  SqliteStatement q(db,
                    "SELECT count(*) FROM (SELECT DISTINCT e.run_id, e.episode FROM campaign_cells "
                    "c JOIN episodes e ON e.run_id = c.run_id AND e.episode < c.episodes WHERE "
                    "c.campaign_id = ?1)");
  q.bind(1, campaign_id);
  return q.step() ? q.column_int(0) : 0;
}

std::vector<CellMetrics> read_cell_metrics(SqliteDb& db, std::int64_t campaign_id) {
  std::vector<MetricColumn> read;
  std::string sql = "SELECT policy, environment, cars";
  for (const CellMetric& m : cell_metric_table()) {
    for (MetricColumn& c : metric_columns(m)) {
      if (c.count == nullptr && c.real == nullptr) continue;
      sql += ", " + c.name;
      read.push_back(std::move(c));
    }
  }
  SqliteStatement q(db, sql + " FROM cell_metrics WHERE campaign_id = ?1 ORDER BY position");
  q.bind(1, campaign_id);
  std::vector<CellMetrics> out;
  while (q.step()) {
    CellMetrics m;
    m.policy = q.column_text(0);
    m.environment = q.column_text(1);
    m.cars = static_cast<int>(q.column_int(2));
    for (std::size_t i = 0; i < read.size(); ++i) {
      const int col = static_cast<int>(i) + 3;
      if (read[i].count != nullptr) m.*read[i].count = q.column_int(col);  // NULL: 0
      if (read[i].real != nullptr) m.*read[i].real = column_or_nan(q, col);
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace ecosim
