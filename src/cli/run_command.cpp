#include "cli/run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "cli/progress.hpp"
#include "config/vehicle_file.hpp"
#include "experiment/episode_runner.hpp"
#include "experiment/policy_factory.hpp"
#include "results/episode_results.hpp"
#include "sumo/scenario_files.hpp"
#include "sumo/sumo_traffic.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"
#include "util/utc_time.hpp"

namespace ecosim {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

struct RunOptions {
  std::string sumocfg;
  std::string config;
  std::optional<int> episodes;
  std::optional<std::uint64_t> seed;
  std::string out;
  std::string cars;
  std::optional<int> episode_steps;
  std::string record;
  std::string ego_policy;
  int workers = 1;
  std::string shard;
  bool quiet = false;
};

// "25" or "21-30" into traffic.cars.
void apply_cars(const std::string& text, ExperimentConfig& c) {
  int lo = 0, hi = 0;
  char dash = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d", &lo, &dash, &hi);
  if (n == 1) hi = lo;
  if (!((n == 1) || (n == 3 && dash == '-')) || lo < 0 || hi < lo || hi > 200) {
    throw InputError("--cars: expected N or MIN-MAX (0..200), found '" + text + "'");
  }
  c.cars_min = lo;
  c.cars_max = hi;
}

std::pair<int, int> parse_shard(const std::string& text) {
  int i = 0, n = 1;
  char slash = 0;
  if (text.empty()) return {0, 1};
  if (std::sscanf(text.c_str(), "%d%c%d", &i, &slash, &n) != 3 || slash != '/' || n < 1 || i < 0 ||
      i >= n) {
    throw InputError("--shard: expected I/N with 0 <= I < N, found '" + text + "'");
  }
  return {i, n};
}

ExperimentConfig resolve_config(const RunOptions& o) {
  const std::filesystem::path sumocfg = o.sumocfg;
  const std::filesystem::path file = o.config.empty() ? sumocfg.parent_path() / "experiment.yaml"
                                                      : std::filesystem::path(o.config);
  if (!std::filesystem::exists(file)) {
    throw InputError(
        file.string() + ": no experiment configuration" +
        (o.config.empty() ? " beside " + sumocfg.string() + " (pass --config FILE)" : ""));
  }
  ExperimentConfig c = load_experiment_config(file);
  c.sumocfg = std::filesystem::absolute(sumocfg).lexically_normal();
  if (o.episodes) c.episodes = *o.episodes;
  if (o.seed) c.seed = *o.seed;
  if (!o.out.empty()) c.out = o.out;
  if (!o.cars.empty()) apply_cars(o.cars, c);
  if (o.episode_steps) c.episode_steps = *o.episode_steps;
  if (!o.record.empty()) c.record_steps = o.record == "none" ? RecordSteps::None : RecordSteps::All;
  if (!o.ego_policy.empty()) c.ego_policy = o.ego_policy;
  if (c.vehicle.empty()) c.vehicle = default_vehicle_path();
  c.vehicle = std::filesystem::absolute(c.vehicle).lexically_normal();
  if (c.out.empty()) {
    throw InputError(file.string() +
                     ": record.out: expected a results database (or --out FILE), found none");
  }
  validate_experiment_config(c);
  return c;
}

EpisodePolicies make_policies(const ExperimentConfig& c) {
  EpisodePolicies p;
  const std::string f = c.file.string() + ": ";
  if (c.ego_policy == "fsm") {
    p.ego_fsm = std::make_shared<FsmController>();
    p.ego = make_policy("level0", 0, f + "ego.policy");  // unused while the FSM drives
  } else {
    p.ego = make_policy(c.ego_policy, 0, f + "ego.policy");
  }
  for (int k = 0; k < 3; ++k) {
    p.level[static_cast<std::size_t>(k)] =
        make_policy(c.level_policy[static_cast<std::size_t>(k)], kLevelKObservations,
                    f + "traffic.policies.level" + std::to_string(k));
  }
  return p;
}

// One worker: its own SUMO and database connection, the given episodes in order.
void run_episodes(const ExperimentConfig& c, const VehicleFile& vehicle,
                  const EpisodePolicies& policies, const std::vector<int>& episodes,
                  std::int64_t run_id, Progress* progress) {
  SumoTraffic traffic({c.sumocfg, c.seed});
  EpisodeRunner runner(traffic, c, vehicle.params, policies);
  SqliteDb db = SqliteDb::open_for_writing(c.out);
  const bool record = c.record_steps == RecordSteps::All;
  int done = 0;
  for (int k : episodes) {
    if (g_interrupted) break;
    Rng rng = Rng::for_stream(c.seed, static_cast<std::uint64_t>(k));
    const EpisodeSpec spec = draw_episode(c, traffic.road(), traffic.vehicle_length_m(), k, rng);
    const EpisodeResult result = runner.run(spec, rng, record);
    write_episode(db, run_id, c, result, record);
    if (progress != nullptr) progress->update(++done);
  }
}

// Runs `todo` on `workers` processes (episode j of the list on worker j mod workers); the parent
// shows progress from the database. Returns false if a worker failed.
bool run_in_workers(const ExperimentConfig& c, const VehicleFile& vehicle,
                    const EpisodePolicies& policies, const std::vector<int>& todo,
                    std::int64_t run_id, int workers, Progress& progress, SqliteDb& db,
                    int stored_before) {
  std::vector<pid_t> pids;
  std::fflush(nullptr);
  for (int w = 0; w < workers; ++w) {
    std::vector<int> mine;
    for (std::size_t j = static_cast<std::size_t>(w); j < todo.size();
         j += static_cast<std::size_t>(workers)) {
      mine.push_back(todo[j]);
    }
    const pid_t pid = fork();
    if (pid < 0) throw Error("cannot start worker process");
    if (pid == 0) {
      int code = 0;
      try {
        run_episodes(c, vehicle, policies, mine, run_id, nullptr);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ecosim: error: worker %d: %s\n", w, e.what());
        code = 1;
      }
      std::fflush(nullptr);
      _exit(code);
    }
    pids.push_back(pid);
  }
  bool ok = true;
  SqliteStatement count(db, "SELECT count(*) FROM episodes WHERE run_id = ?1");
  while (!pids.empty()) {
    for (auto it = pids.begin(); it != pids.end();) {
      int status = 0;
      if (waitpid(*it, &status, WNOHANG) == *it) {
        ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
        it = pids.erase(it);
      } else {
        ++it;
      }
    }
    count.bind(1, run_id);
    if (count.step()) progress.update(static_cast<int>(count.column_int(0)) - stored_before);
    count.reset();
    if (!pids.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  return ok;
}

void print_summary(SqliteDb& db, std::int64_t run_id, const std::filesystem::path& out) {
  // MPGe is also shown over the episodes without an ego collision: an episode cut short starts
  // with kinetic energy it never paid for, which inflates its MPGe (docs/training.md).
  SqliteStatement q(
      db,
      "SELECT count(*), 100.0 * avg(collision_step IS NOT NULL), avg(ego_lane_changes), "
      "avg(mpge), avg(mean_speed_mps), sum(collisions), sum(sumo_only_collisions), "
      "avg(CASE WHEN collision_step IS NULL THEN mpge END) "
      "FROM episodes WHERE run_id = ?1");
  q.bind(1, run_id);
  if (!q.step()) return;
  std::printf("%10s %16s %19s %8s %12s %18s\n", "episodes", "collision rate", "lane changes / ep",
              "MPGe", "mean speed", "MPGe w/o collision");
  char mpge_clean[32] = "-";  // no episode without an ego collision
  if (!q.column_is_null(7)) {
    std::snprintf(mpge_clean, sizeof mpge_clean, "%.1f", q.column_double(7));
  }
  std::printf("%10lld %14.1f %% %19.2f %8.1f %8.2f m/s %18s\n",
              static_cast<long long>(q.column_int(0)), q.column_double(1), q.column_double(2),
              q.column_double(3), q.column_double(4), mpge_clean);
  std::printf("all collisions: %lld (SUMO reported %lld pairs the geometric rule did not)\n",
              static_cast<long long>(q.column_int(5)), static_cast<long long>(q.column_int(6)));
  std::printf("results: %s (run %lld)\n", out.c_str(), static_cast<long long>(run_id));
}

int execute(const RunOptions& o, const std::string& command_line) {
  const ExperimentConfig c = resolve_config(o);
  const auto [shard_i, shard_n] = parse_shard(o.shard);
  const VehicleFile vehicle = load_vehicle_file(c.vehicle);
  const EpisodePolicies policies = make_policies(c);

  RunRecord run;
  run.kind = "run";
  run.command_line = command_line;
  run.config_text = resolved_config_yaml(c);
  ExperimentConfig identity = c;  // a rerun with more episodes or another --out continues the run
  identity.episodes = 0;
  identity.out.clear();
  const std::string identity_text = resolved_config_yaml(identity);
  run.sumo_version = SumoTraffic::version();
  run.seed = static_cast<std::int64_t>(c.seed);
  run.started_at = utc_now_iso8601();
  run.files.push_back({"experiment", c.file, read_text_file(c.file)});
  int n = 0;
  for (const auto& f : scenario_files(c.sumocfg)) {
    run.files.push_back({"scenario:" + std::to_string(n++), f, read_text_file(f)});
  }
  for (const auto& f : vehicle.files) run.files.push_back(f);
  if (!is_builtin_policy(c.ego_policy))
    run.files.push_back(policy_input("policy:ego", c.ego_policy));
  for (int k = 0; k < 3; ++k) {
    const std::string& spec = c.level_policy[static_cast<std::size_t>(k)];
    if (!is_builtin_policy(spec))
      run.files.push_back(policy_input("policy:level" + std::to_string(k), spec));
  }
  // Same configuration and same input contents: the same run (the experiment file itself is
  // covered by the resolved configuration, which leaves out episodes and out).
  run.run_key = identity_text + input_fingerprints(run.files, {"experiment"});

  SqliteDb db = SqliteDb::open_for_writing(c.out);
  const RunHandle h = open_run(db, run);
  std::vector<int> todo;
  for (int k = 0; k < c.episodes; ++k) {
    if (k % shard_n == shard_i && !h.episodes_done.count(k)) todo.push_back(k);
  }
  if (h.resumed && !todo.empty()) mark_run_unfinished(db, h.run_id);
  if (!o.quiet) {
    std::fprintf(stderr,
                 "ecosim run: %s, run %lld%s: %zu of %d episodes to run (seed %llu, %d worker%s)\n",
                 c.out.c_str(), static_cast<long long>(h.run_id), h.resumed ? " (continuing)" : "",
                 todo.size(), c.episodes, static_cast<unsigned long long>(c.seed), o.workers,
                 o.workers == 1 ? "" : "s");
  }
  g_interrupted = false;
  auto* previous = std::signal(SIGINT, on_interrupt);
  Progress progress("episodes", static_cast<int>(todo.size()), !o.quiet);
  bool ok = true;
  if (o.workers <= 1 || todo.size() <= 1) {
    run_episodes(c, vehicle, policies, todo, h.run_id, &progress);
  } else {
    ok = run_in_workers(c, vehicle, policies, todo, h.run_id, o.workers, progress, db,
                        static_cast<int>(h.episodes_done.size()));
  }
  progress.finish();
  std::signal(SIGINT, previous);

  SqliteStatement stored(db, "SELECT count(*) FROM episodes WHERE run_id = ?1");
  stored.bind(1, h.run_id);
  stored.step();
  const auto have = stored.column_int(0);
  if (have >= c.episodes) finish_run(db, h.run_id, utc_now_iso8601());
  if (!o.quiet) print_summary(db, h.run_id, c.out);
  if (!ok) throw Error("a worker failed; the episodes it finished are stored, rerun to complete");
  if (g_interrupted) {
    std::fprintf(stderr,
                 "ecosim run: interrupted with %lld of %d episodes stored; run the same "
                 "command again to continue\n",
                 static_cast<long long>(have), c.episodes);
    return 130;
  }
  return 0;
}

}  // namespace

std::function<int()> add_run_command(CLI::App& app, const std::string& command_line) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run co-simulation episodes on a SUMO scenario and store them in SQLite");
  cmd->footer(
      "The experiment configuration (docs/experiment-config.md) is read from experiment.yaml "
      "beside SCENARIO unless --config names another file; options override its keys. Running the "
      "same command again into the same database adds nothing; after an interruption it runs "
      "only the missing episodes.");
  cmd->add_option("SCENARIO", o->sumocfg, "SUMO configuration (.sumocfg) of a 3-lane ring scenario")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--config", o->config,
                  "Experiment YAML (default: experiment.yaml beside SCENARIO)");
  cmd->add_option("--episodes", o->episodes, "Number of episodes (episodes)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "Run seed (seed); episode k draws from (seed, k)");
  cmd->add_option("--out", o->out, "Results database (record.out)");
  cmd->add_option("--cars", o->cars, "Surrounding cars n_c: N or MIN-MAX (traffic.cars)");
  cmd->add_option("--episode-steps", o->episode_steps, "1-s steps per episode (episode_steps)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--record", o->record, "Per-step rows: all or none (record.steps)")
      ->check(CLI::IsMember({"all", "none"}));
  cmd->add_option(
      "--ego-policy", o->ego_policy,
      "Ego policy: level0, random, constant:<action>, fsm or a policy file (ego.policy)");
  cmd->add_option("--workers", o->workers,
                  "Processes on this machine, each with its own SUMO (default 1); results do not "
                  "depend on it")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--shard", o->shard,
                  "Run only episodes k with k mod N == I (I/N), for several machines writing "
                  "separate databases or one shared one");
  cmd->add_flag("--quiet", o->quiet, "No progress or summary output");
  return [o, command_line]() { return execute(*o, command_line); };
}

}  // namespace ecosim
