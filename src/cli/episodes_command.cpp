#include "cli/episodes_command.hpp"

#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include "cli/command_options.hpp"
#include "results/episode_listing.hpp"
#include "util/whole_numbers.hpp"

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
  EpisodeFilter f;
  f.run = o.run;
  f.collisions_only = o.collisions;
  f.kind = o.kind;
  f.recorded_only = o.recorded;
  f.limit = o.limit;
  const EpisodeListing listing = list_episodes(db, f);
  std::printf("%5s %7s  %-24s %4s %5s  %-18s %4s %7s %6s %6s %5s\n", "run", "episode", "ego policy",
              "cars", "steps", "ego collision", "lc", "MPGe", "m/s", "SOC0", "steps");
  for (const EpisodeListRow& r : listing.rows) {
    std::string policy = r.policy;
    if (const auto slash = policy.rfind('/'); slash != std::string::npos)
      policy = policy.substr(slash + 1);
    char collision[40] = "-";
    if (r.collision_kind) {
      std::snprintf(collision, sizeof collision, "%s at %.0f s", r.collision_kind->c_str(),
                    r.collision_time_s);
    }
    char mpge[16] = "-";  // NULL when E_batt <= 0
    if (r.mpge) std::snprintf(mpge, sizeof mpge, "%.1f", *r.mpge);
    std::printf("%5lld %7lld  %-24.24s %4lld %5lld  %-18s %4lld %7s %6.2f %6.1f %5s\n",
                static_cast<long long>(r.run_id), static_cast<long long>(r.episode), policy.c_str(),
                static_cast<long long>(r.cars), static_cast<long long>(r.steps), collision,
                static_cast<long long>(r.ego_lane_changes), mpge, r.mean_speed_mps, r.soc_start_pct,
                r.recorded ? "yes" : "no");
  }
  const auto shown = static_cast<long long>(listing.rows.size());
  std::printf(
      "%lld of %lld matching episodes shown%s; replay one with: ecosim replay %s --run RUN "
      "--episode EPISODE\n",
      shown, static_cast<long long>(listing.matching),
      shown < listing.matching ? " (--limit for more)" : "", o.db.c_str());
  return 0;
}

}  // namespace

std::function<int()> add_episodes_command(CLI::App& app) {
  auto o = std::make_shared<EpisodesOptions>();
  CLI::App* cmd =
      add_command(app, "episodes", "List the stored episodes of a results database", "");
  add_input_file(cmd, "RESULTS", o->db, "Results database (SQLite)");
  add_whole_option(cmd, "--run", o->run, 1, std::numeric_limits<std::int64_t>::max(),
                   "Only this run");
  cmd->add_flag("--collisions", o->collisions, "Only episodes that ended in an ego collision");
  cmd->add_option("--kind", o->kind, "Only ego collisions of this kind")
      ->check(CLI::IsMember({"rear_end", "merge", "lane_swap", "pass_through"}));
  cmd->add_flag("--recorded", o->recorded, "Only episodes recorded with steps (replayable)");
  add_whole_option(cmd, "--limit", o->limit, 1, kMaxCount, "Rows to show (default 50)");
  return [o]() { return execute(*o); };
}

}  // namespace ecosim
