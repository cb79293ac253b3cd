#include "results/merge_results.hpp"

#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>

#include "plan/run_record.hpp"
#include "results/results_schema.hpp"
#include "results/row_copy.hpp"
#include "results/sqlite_db.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"
#include "util/utc_time.hpp"

namespace ecosim {
namespace {

// A run's identity: its kind and run_key (how a rerun finds it).
using Identity = std::string;

struct InputRun {
  std::int64_t run_id;
  std::int64_t seed;
  std::set<int> episodes;
  std::int64_t target = -1;    // the episodes its configuration asks for (-1: none stated)
  bool campaign_cell = false;  // its target is the cell's (compared with the campaigns)
};

// What a campaign asks for: episodes per cell, and each cell's episodes.
struct CampaignTargets {
  std::int64_t per_cell = 0;
  std::map<std::string, std::int64_t> cells;  // "policy / environment / n_c" -> episodes
};

struct Input {
  std::filesystem::path file;
  std::map<Identity, InputRun> runs;
  std::map<std::string, CampaignTargets> campaigns;  // by campaign key
};

std::int64_t episodes_target(const std::string& config_text) {
  static const std::regex episodes_line("^episodes: ([0-9]+)$", std::regex::multiline);
  std::smatch m;
  return std::regex_search(config_text, m, episodes_line) ? std::stoll(m[1]) : -1;
}

int schema_version(SqliteDb& db) {
  SqliteStatement s(db, "PRAGMA user_version");
  return s.step() ? static_cast<int>(s.column_int(0)) : 0;
}

Input read_input(const std::filesystem::path& file) {
  SqliteDb db = SqliteDb::open_read_only(file);
  const int v = schema_version(db);
  if (v != kResultsSchemaVersion) {
    throw InputError(file.string() + ": results schema version " + std::to_string(v) +
                     ", expected " + std::to_string(kResultsSchemaVersion) +
                     " (merge joins databases written by the same ecosim version)");
  }
  Input in{file, {}, {}};
  SqliteStatement runs(db,
                       "SELECT run_id, kind, coalesce(run_key, ''), coalesce(seed, -1), "
                       "coalesce(config_text, '') FROM runs ORDER BY run_id");
  while (runs.step()) {
    const std::int64_t run_id = runs.column_int(0);
    const std::string kind = runs.column_text(1);
    const std::optional<RunKind> k = parse_run_kind(kind);
    if (k != RunKind::Run && k != RunKind::Eval) {
      throw InputError(file.string() + ": run " + std::to_string(run_id) + " is a '" + kind +
                       "' run; merge joins the shards of `run` and `eval` commands");
    }
    const auto [it, fresh] = in.runs.emplace(
        kind + "\n" + runs.column_text(2),
        InputRun{run_id, runs.column_int(3), {}, episodes_target(runs.column_text(4))});
    if (!fresh) {
      throw InputError(file.string() + ": runs " + std::to_string(it->second.run_id) + " and " +
                       std::to_string(run_id) +
                       " have the same identity (kind and run_key): expected each run once, as "
                       "ecosim writes them; the database was edited or is damaged; nothing was "
                       "merged");
    }
  }
  std::map<std::int64_t, InputRun*> by_id;
  for (auto& [id, r] : in.runs) by_id[r.run_id] = &r;
  SqliteStatement eps(db, "SELECT run_id, episode FROM episodes ORDER BY run_id, episode");
  while (eps.step()) {
    const auto it = by_id.find(eps.column_int(0));
    if (it == by_id.end()) {
      throw InputError(file.string() + ": episode " + std::to_string(eps.column_int(1)) +
                       " belongs to run " + std::to_string(eps.column_int(0)) +
                       ", which is not in its runs table: expected every episode to have its "
                       "run; the database was edited or is damaged; nothing was merged");
    }
    it->second->episodes.insert(static_cast<int>(eps.column_int(1)));
  }
  SqliteStatement cell_runs(db, "SELECT DISTINCT run_id FROM campaign_cells");
  while (cell_runs.step()) {
    if (const auto it = by_id.find(cell_runs.column_int(0)); it != by_id.end()) {
      it->second->campaign_cell = true;
    }
  }
  SqliteStatement camps(db, "SELECT campaign_key, episodes_per_cell FROM campaigns");
  while (camps.step()) in.campaigns[camps.column_text(0)].per_cell = camps.column_int(1);
  SqliteStatement cells(db,
                        "SELECT k.campaign_key, c.policy, c.environment, c.cars, c.episodes "
                        "FROM campaign_cells c JOIN campaigns k USING (campaign_id)");
  while (cells.step()) {
    in.campaigns[cells.column_text(0)].cells[cells.column_text(1) + " / " + cells.column_text(2) +
                                             " / n_c = " + std::to_string(cells.column_int(3))] =
        cells.column_int(4);
  }
  return in;
}

std::string describe(const Identity& id, const InputRun& r) {
  return "a '" + id.substr(0, id.find('\n')) + "' run with seed " + std::to_string(r.seed);
}

// Every input has the same runs and campaigns as the first, and no episode is in two of them.
void check_same_runs(const Input& a, const Input& b) {
  for (const Input* x : {&a, &b}) {
    const Input* y = x == &a ? &b : &a;
    for (const auto& [id, r] : x->runs) {
      if (!y->runs.count(id)) {
        throw InputError(x->file.string() + ": holds " + describe(id, r) + " that " +
                         y->file.string() +
                         " does not: the databases are not shards of one command (another "
                         "configuration, seed, campaign or input file)");
      }
    }
  }
  const auto keys = [](const Input& x) {
    std::set<std::string> k;
    for (const auto& [key, _] : x.campaigns) k.insert(key);
    return k;
  };
  if (keys(a) != keys(b)) {
    throw InputError(b.file.string() + ": its campaigns differ from those of " + a.file.string() +
                     ": the databases are not shards of one campaign");
  }
  // Shards of one command ask for the same episodes: with different --episodes-per-cell (or
  // --episodes) the merged targets, and so whether a cell is finished, would depend on the order of
  // the inputs.
  const auto disagree = [&](const std::string& what, std::int64_t na, std::int64_t nb) {
    throw InputError(b.file.string() + ": asks for " + std::to_string(nb) + " episodes " + what +
                     ", " + a.file.string() + " for " + std::to_string(na) +
                     ": the shards were made with different --episodes-per-cell or --episodes; "
                     "rerun them with the same command; nothing was merged");
  };
  for (const auto& [key, ta] : a.campaigns) {
    const CampaignTargets& tb = b.campaigns.at(key);
    if (ta.per_cell != tb.per_cell) disagree("per cell", ta.per_cell, tb.per_cell);
    for (const auto& [cell, n] : ta.cells) {
      const auto it = tb.cells.find(cell);
      if (it != tb.cells.end() && it->second != n) disagree("in cell " + cell, n, it->second);
    }
  }
  for (const auto& [id, r] : a.runs) {
    const InputRun& rb = b.runs.at(id);
    if (r.campaign_cell || rb.campaign_cell) continue;  // the cells' checks above
    if (r.target != rb.target) disagree("in " + describe(id, r), r.target, rb.target);
  }
}

// Every input (and a non-empty output) has the same runs and campaigns as the first, and no
// episode is in two of them.
void check_inputs(const std::vector<Input>& inputs, const Input* existing) {
  std::map<Identity, std::map<int, const std::filesystem::path*>> seen;
  if (existing != nullptr) {
    check_same_runs(inputs.front(), *existing);
    for (const auto& [id, r] : existing->runs) {
      for (int k : r.episodes) seen[id][k] = &existing->file;
    }
  }
  for (const Input& in : inputs) {
    check_same_runs(inputs.front(), in);
    for (const auto& [id, r] : in.runs) {
      for (int k : r.episodes) {
        const auto [it, fresh] = seen[id].emplace(k, &in.file);
        if (!fresh) {
          throw InputError(in.file.string() + ": episode " + std::to_string(k) + " of " +
                           describe(id, r) + " is also in " + it->second->string() +
                           " (the same shard twice?); nothing was merged");
        }
      }
    }
  }
}

std::optional<std::int64_t> find_id(SqliteDb& db, const std::string& sql, const std::string& a,
                                    const std::string& b = {}) {
  SqliteStatement q(db, sql);
  q.bind(1, a);
  if (!b.empty()) q.bind(2, b);
  if (q.step()) return q.column_int(0);
  return std::nullopt;
}

void copy_input(SqliteDb& out, const Input& in, MergeSummary& s) {
  SqliteDb db = SqliteDb::open_read_only(in.file);
  std::map<std::int64_t, std::int64_t> run_map;
  // In the input's order, so that run ids follow the order the command created the runs in.
  std::map<std::int64_t, std::pair<const Identity*, const InputRun*>> ordered;
  for (const auto& [id, r] : in.runs) ordered[r.run_id] = {&id, &r};
  for (const auto& [_, entry] : ordered) {
    const Identity& id = *entry.first;
    const InputRun& r = *entry.second;
    const std::string kind = id.substr(0, id.find('\n'));
    const std::string key = id.substr(id.find('\n') + 1);
    std::optional<std::int64_t> to = find_id(
        out, "SELECT run_id FROM runs WHERE kind = ?1 AND coalesce(run_key, '') = ?2", kind, key);
    if (!to) {
      copy_rows(out, db, "runs", "run_id", r.run_id, 0, {}, nullptr, /*skip_key=*/true);
      to = out.last_insert_rowid();
      copy_rows(out, db, "run_files", "run_id", r.run_id, *to);
      ++s.runs_added;
    } else {
      ++s.runs_continued;
    }
    run_map[r.run_id] = *to;
    s.episodes += copy_episode_rows(out, db, r.run_id, *to);
  }
  SqliteStatement camps(db, "SELECT campaign_id, campaign_key FROM campaigns");
  while (camps.step()) {
    const std::int64_t from = camps.column_int(0);
    std::optional<std::int64_t> to = find_id(
        out, "SELECT campaign_id FROM campaigns WHERE campaign_key = ?1", camps.column_text(1));
    if (!to) {
      copy_rows(out, db, "campaigns", "campaign_id", from, 0, {}, nullptr, /*skip_key=*/true);
      to = out.last_insert_rowid();
      copy_rows(out, db, "campaign_cells", "campaign_id", from, *to, "run_id", &run_map);
      ++s.campaigns;
    }
  }
}

// A run is finished once it holds the episodes its configuration asks for; a campaign once every
// cell does.
void settle_finished(SqliteDb& out) {
  const std::string now = utc_now_iso8601();
  SqliteStatement runs(out,
                       "SELECT run_id, config_text, (SELECT count(*) FROM episodes e WHERE "
                       "e.run_id = r.run_id) FROM runs r WHERE finished_at IS NULL");
  SqliteStatement fin(out, "UPDATE runs SET finished_at = ?2 WHERE run_id = ?1");
  while (runs.step()) {
    const std::int64_t target = episodes_target(runs.column_text(1));
    if (target >= 0 && runs.column_int(2) >= target) {
      fin.bind(1, runs.column_int(0)).bind(2, now);
      fin.run();
    }
  }
  out.exec("UPDATE campaigns SET finished_at = '" + now +
           "' WHERE finished_at IS NULL AND NOT EXISTS (SELECT 1 FROM campaign_cells c WHERE "
           "c.campaign_id = campaigns.campaign_id AND (SELECT count(*) FROM episodes e WHERE "
           "e.run_id = c.run_id AND e.episode < c.episodes) < c.episodes)");
}

}  // namespace

MergeSummary merge_results(const std::filesystem::path& out,
                           const std::vector<std::filesystem::path>& inputs) {
  require_regular_if_exists(out, "OUT");
  std::vector<Input> in;
  for (const auto& f : inputs) {
    if (file_exists(out) && std::filesystem::equivalent(f, out)) {
      throw InputError(f.string() + ": is the output database too; merge into a new file");
    }
    in.push_back(read_input(f));
  }
  std::optional<Input> existing;
  if (file_exists(out) && std::filesystem::file_size(out) > 0) {
    existing = read_input(out);
  }
  check_inputs(in, existing ? &*existing : nullptr);
  SqliteDb db = SqliteDb::open_for_writing(out);
  ensure_results_schema(db);
  MergeSummary s;
  SqliteTransaction tx(db);
  for (const Input& i : in) copy_input(db, i, s);
  settle_finished(db);
  tx.commit();
  return s;
}

}  // namespace ecosim
