#include "cli/run_command.hpp"

#include <cstdio>
#include <memory>
#include <optional>

#include "cli/command_options.hpp"
#include "cli/job_progress.hpp"
#include "jobs/distributed.hpp"
#include "jobs/run_job.hpp"
#include "plan/command_inputs.hpp"
#include "plan/plan.hpp"
#include "plan/run_record.hpp"
#include "results/run_summary.hpp"
#include "sumo/sumo_traffic.hpp"
#include "training/training_config.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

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
  std::string addon;
  int workers = 1;
  std::string shard;
  std::vector<std::string> sets;
  bool quiet = false;
};

ConfigOverrides overrides_of(const RunOptions& o) {
  ConfigOverrides v;
  v.episodes = o.episodes;
  v.seed = o.seed;
  if (!o.out.empty()) v.out = o.out;
  if (!o.cars.empty()) v.cars = parse_cars(o.cars);
  v.episode_steps = o.episode_steps;
  if (!o.record.empty()) v.record = o.record == "none" ? RecordSteps::None : RecordSteps::All;
  if (!o.ego_policy.empty()) v.ego_policy = o.ego_policy;
  if (!o.addon.empty()) {
    v.ego_addon = o.addon == "return_to_lane" ? EgoAddon::ReturnToLane : EgoAddon::None;
  }
  return v;
}

void print_summary(const RunSummary& s, const std::filesystem::path& out, std::int64_t run_id) {
  std::printf("%10s %16s %19s %8s %12s %18s\n", "episodes", "collision rate", "lane changes / ep",
              "MPGe", "mean speed", "MPGe w/o collision");
  char mpge_clean[32] = "-";  // no episode without an ego collision
  if (s.mpge_without_collision) {
    std::snprintf(mpge_clean, sizeof mpge_clean, "%.1f", *s.mpge_without_collision);
  }
  std::printf("%10lld %14.1f %% %19.2f %8.1f %8.2f m/s %18s\n", static_cast<long long>(s.episodes),
              s.collision_rate_pct, s.lane_changes, s.mpge, s.mean_speed_mps, mpge_clean);
  std::printf("all collisions: %lld (SUMO reported %lld pairs the geometric rule did not)\n",
              static_cast<long long>(s.collisions), static_cast<long long>(s.sumo_only_collisions));
  std::printf("results: %s (run %lld)\n", out.c_str(), static_cast<long long>(run_id));
}

int execute(const RunOptions& o, const std::string& command_line) {
  PlanRequest request;
  request.kind = RunKind::Run;
  request.config = load_run_or_training_config(o.sumocfg, o.config, o.sets);
  request.config_role = "experiment";
  request.overrides = overrides_of(o);
  request.command_line = command_line;
  request.sumo_version = SumoTraffic::version();
  const Plan plan = make_plan(std::move(request));
  const ExperimentConfig& c = plan.config;
  DistributedRanks* ranks = distributed_ranks();
  if (ranks != nullptr && ranks->rank() != 0) {
    // Another rank of an MPI job: runs what rank 0 hands out; rank 0 prints and stores.
    ranks->work(run_episode_work(plan, make_sumo_traffic));
    return 0;
  }
  const auto shard = parse_shard(o.shard);
  check_outputs_distinct({{"record.out", c.out}}, named_inputs(plan.run.files));
  check_scenario(plan);
  Job job = make_run_job(plan, shard);
  const std::int64_t run_id = job.run_ids().front();
  if (!o.quiet) {
    std::fprintf(stderr,
                 "ecosim run: %s, run %lld%s: %zu of %d episodes to run (seed %llu, %d %s)\n",
                 c.out.c_str(), static_cast<long long>(run_id),
                 job.resumed() ? " (continuing)" : "", job.todo().size(), c.episodes,
                 static_cast<unsigned long long>(c.seed), ranks ? ranks->size() : o.workers,
                 ranks ? "MPI ranks" : (o.workers == 1 ? "worker" : "workers"));
  }
  const JobEnd end =
      run_with_progress(job, static_cast<int>(job.todo().size()), !o.quiet, o.workers, ranks);
  const std::int64_t have = job.finish();
  if (!o.quiet) print_summary(read_run_summary(job.db(), run_id), c.out, run_id);
  return job_exit_code(end, "run", have, c.episodes);
}

}  // namespace

std::function<int()> add_run_command(CLI::App& app, const std::string& command_line) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = add_command(
      app, "run", "Run co-simulation episodes on a SUMO scenario and store them in SQLite",
      "The experiment configuration (docs/experiment-config.md) is read from experiment.yaml "
      "beside SCENARIO unless --config names another file; options override its keys. Running the "
      "same command again into the same database adds nothing; after an interruption it runs "
      "only the missing episodes.");
  add_input_file(cmd, "SCENARIO", o->sumocfg,
                 "SUMO configuration (.sumocfg) of a 3-lane ring scenario");
  cmd->add_option("--config", o->config,
                  "Experiment YAML, or a training YAML run as the experiment it holds (default: "
                  "experiment.yaml beside SCENARIO)");
  add_episodes_option(cmd, o->episodes, "Number of episodes (episodes)");
  add_whole_option(cmd, "--seed", o->seed, 0, kMaxSeed,
                   "Run seed (seed); episode k draws from (seed, k)");
  cmd->add_option("--out", o->out, "Results database (record.out)");
  cmd->add_option("--cars", o->cars, "Surrounding cars n_c: N or MIN-MAX (traffic.cars)");
  add_whole_option(cmd, "--episode-steps", o->episode_steps, 1, kMaxEpisodeSteps,
                   "1-s steps per episode (episode_steps)");
  cmd->add_option("--record", o->record, "Per-step rows: all or none (record.steps)")
      ->check(CLI::IsMember({"all", "none"}));
  cmd->add_option(
      "--ego-policy", o->ego_policy,
      "Ego policy: level0, random, constant:<action>, fsm or a policy file (ego.policy)");
  cmd->add_option("--addon", o->addon,
                  "Safety add-on around the ego: none or return_to_lane, which gives up a lane "
                  "change when a problem scenario starts (ego.addon; docs/evaluation.md)")
      ->check(CLI::IsMember({"none", "return_to_lane"}));
  add_whole_option(cmd, "--workers", o->workers, 1, 256,
                   "Processes on this machine, each with its own SUMO (default 1); results do "
                   "not depend on it");
  cmd->add_option("--shard", o->shard,
                  "Run only episodes k with k mod N == I (I/N), for several machines writing "
                  "separate databases or one shared one");
  add_set_option(cmd, o->sets);
  add_quiet_flag(cmd, o->quiet);
  return [o, command_line]() { return execute(*o, command_line); };
}

}  // namespace ecosim
