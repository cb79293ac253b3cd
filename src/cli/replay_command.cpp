#include "cli/replay_command.hpp"

#include <cstdio>
#include <limits>
#include <memory>

#include "cli/command_options.hpp"
#include "replay/traci_replay.hpp"
#include "util/file_kind.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

struct ReplayCliOptions {
  std::string db;
  int episode = 0;
  std::int64_t run = 0;
  ReplayOptions replay;
  std::string screenshots;
};

int execute(ReplayCliOptions o) {
  const StoredEpisode e = load_stored_episode(o.db, o.run, o.episode);
  o.replay.screenshots = o.screenshots;
  // The scenario may ship view settings for replay (e.g. the "real world" scheme).
  if (const auto view = e.sumocfg.parent_path() / "replay-view.xml"; file_exists(view)) {
    o.replay.gui_settings = view;
  }
  std::fprintf(stderr, "ecosim replay: run %lld, episode %d (%s ego, %d steps%s) in %s\n",
               static_cast<long long>(e.run_id), e.episode, e.policy.c_str(), e.steps,
               e.collision_kind.empty()
                   ? ""
                   : (", ego " + e.collision_kind + " collision at " +
                      std::to_string(static_cast<int>(e.collision_time_s)) + " s")
                         .c_str(),
               o.replay.headless ? "sumo (headless)" : "sumo-gui");
  const ReplayReport r = replay_episode(e, o.replay);
  std::printf("replayed     %d steps of %d vehicles\n", r.steps, r.vehicles);
  if (o.replay.verify) {
    std::printf("verified     largest position error %.6f m, %d lane mismatches\n",
                r.max_position_error_m, r.lane_mismatches);
  }
  if (r.screenshots > 0)
    std::printf("screenshots  %d in %s\n", r.screenshots, o.screenshots.c_str());
  return o.replay.verify && (r.max_position_error_m > 0.01 || r.lane_mismatches > 0) ? 1 : 0;
}

}  // namespace

std::function<int()> add_replay_command(CLI::App& app) {
  auto o = std::make_shared<ReplayCliOptions>();
  CLI::App* cmd = add_command(
      app, "replay",
      "Replay a stored episode in sumo-gui (or headless in sumo) from a results database",
      "Works offline from the database and the scenario files named in its run row; they "
      "must be unchanged. `ecosim episodes RESULTS.db` lists the episodes. Colours: ego "
      "red, level-0 grey, level-1 yellow, level-2 blue; the view follows the ego.");
  add_input_file(cmd, "RESULTS", o->db, "Results database (SQLite)");
  add_whole_option(cmd, "--episode", o->episode, 0, kMaxCount, "Episode to replay");
  cmd->get_option("--episode")->required();
  add_whole_option(cmd, "--run", o->run, 1, std::numeric_limits<std::int64_t>::max(),
                   "Run holding the episode (default: the newest run that has it)");
  add_whole_option(cmd, "--delay", o->replay.delay_ms, 0, 3600000,
                   "sumo-gui delay per step in ms (default 100)");
  add_whole_option(cmd, "--begin", o->replay.begin_s, 0, kMaxCount,
                   "First second shown (default 0)");
  add_whole_option(cmd, "--end", o->replay.end_s, 0, kMaxCount,
                   "Last second shown (default: the episode's end)");
  cmd->add_option("--screenshots", o->screenshots, "Directory for PNG screenshots (GUI only)");
  add_whole_option(cmd, "--every", o->replay.every, 1, kMaxCount,
                   "A screenshot every K steps (default 10)");
  add_number_option(cmd, "--zoom", o->replay.zoom, 1, 100000,
                    "View zoom in percent around the ego (default 300)");
  cmd->add_flag("--headless", o->replay.headless,
                "Use plain sumo instead of sumo-gui (tests, servers)");
  cmd->add_flag("--verify", o->replay.verify,
                "Compare every vehicle with its stored position and lane after each step; exit 1 "
                "beyond 1 cm or on a lane mismatch");
  return [o]() { return execute(*o); };
}

}  // namespace ecosim
