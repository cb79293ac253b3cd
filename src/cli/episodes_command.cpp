#include "cli/episodes_command.hpp"

#include <cstdio>
#include <memory>
#include <optional>

#include "results/sqlite_db.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

struct EpisodesOptions {
  std::string db;
  std::optional<std::int64_t> run;
  bool collisions = false;
  std::string kind;
  bool recorded = false;
  int limit = 50;
};

int execute(const EpisodesOptions& o) {
  SqliteDb db = SqliteDb::open_read_only(o.db);
  {
    SqliteStatement has(db, "SELECT count(*) FROM sqlite_master WHERE name = 'episodes'");
    if (!has.step() || has.column_int(0) == 0) {
      throw InputError(o.db + ": no episodes table (not an ecosim results database?)");
    }
  }
  std::string where = "WHERE 1";
  if (o.run) where += " AND e.run_id = ?1";
  if (o.collisions) where += " AND e.collision_step IS NOT NULL";
  if (!o.kind.empty()) where += " AND e.collision_kind = ?2";
  if (o.recorded) where += " AND e.steps_recorded = 1";
  SqliteStatement q(db,
                    "SELECT e.run_id, e.episode, e.policy, e.cars, e.steps, e.collision_kind, "
                    "e.collision_time_s, e.ego_lane_changes, e.mpge, e.mean_speed_mps, "
                    "e.soc_start_pct, e.steps_recorded, count(*) OVER () "
                    "FROM episodes e " +
                        where + " ORDER BY e.run_id, e.episode LIMIT ?3");
  if (o.run) q.bind(1, *o.run);
  if (!o.kind.empty()) q.bind(2, o.kind);
  q.bind(3, o.limit);
  std::printf("%5s %7s  %-24s %4s %5s  %-18s %4s %7s %6s %6s %5s\n", "run", "episode", "ego policy",
              "cars", "steps", "ego collision", "lc", "MPGe", "m/s", "SOC0", "steps");
  long long total = 0;
  int shown = 0;
  while (q.step()) {
    std::string policy = q.column_text(2);
    if (const auto slash = policy.rfind('/'); slash != std::string::npos)
      policy = policy.substr(slash + 1);
    char collision[40] = "-";
    if (!q.column_is_null(5)) {
      std::snprintf(collision, sizeof collision, "%s at %.0f s", q.column_text(5).c_str(),
                    q.column_double(6));
    }
    char mpge[16] = "-";  // NULL when E_batt <= 0
    if (!q.column_is_null(8)) std::snprintf(mpge, sizeof mpge, "%.1f", q.column_double(8));
    std::printf("%5lld %7lld  %-24.24s %4lld %5lld  %-18s %4lld %7s %6.2f %6.1f %5s\n",
                static_cast<long long>(q.column_int(0)), static_cast<long long>(q.column_int(1)),
                policy.c_str(), static_cast<long long>(q.column_int(3)),
                static_cast<long long>(q.column_int(4)), collision,
                static_cast<long long>(q.column_int(7)), mpge, q.column_double(9),
                q.column_double(10), q.column_int(11) ? "yes" : "no");
    total = q.column_int(12);
    ++shown;
  }
  std::printf(
      "%d of %lld matching episodes shown%s; replay one with: ecosim replay %s --run RUN "
      "--episode EPISODE\n",
      shown, total, shown < total ? " (--limit for more)" : "", o.db.c_str());
  return 0;
}

}  // namespace

std::function<int()> add_episodes_command(CLI::App& app) {
  auto o = std::make_shared<EpisodesOptions>();
  CLI::App* cmd = app.add_subcommand("episodes", "List the stored episodes of a results database");
  cmd->add_option("RESULTS", o->db, "Results database (SQLite)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--run", o->run, "Only this run");
  cmd->add_flag("--collisions", o->collisions, "Only episodes that ended in an ego collision");
  cmd->add_option("--kind", o->kind, "Only ego collisions of this kind")
      ->check(CLI::IsMember({"rear_end", "merge", "lane_swap", "pass_through"}));
  cmd->add_flag("--recorded", o->recorded, "Only episodes recorded with steps (replayable)");
  cmd->add_option("--limit", o->limit, "Rows to show (default 50)")->check(CLI::PositiveNumber);
  return [o]() { return execute(*o); };
}

}  // namespace ecosim
