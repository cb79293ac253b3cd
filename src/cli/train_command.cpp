#include "cli/train_command.hpp"

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/command_options.hpp"
#include "cli/job_progress.hpp"
#include "jobs/distributed.hpp"
#include "sumo/sumo_traffic.hpp"
#include "training/trainer.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

struct TrainCliOptions {
  std::string config;
  std::optional<int> episodes;
  bool restart = false;
  std::vector<std::string> sets;
  bool quiet = false;
};

int execute(const TrainCliOptions& o, const std::string& command_line) {
  // Refused before any input is read: every rank would train the same policy into the same files.
  if (distributed_ranks() != nullptr) {
    throw InputError(
        "ecosim train: expected one process, found an MPI job of " +
        std::to_string(distributed_ranks()->size()) +
        " ranks: a training cannot be split over ranks (each episode's update feeds the next "
        "episode's policy). Run it without mpirun; `run` and `eval` use MPI ranks");
  }
  const TrainingConfig c = load_training_config(o.config, o.sets);
  ConfigOverrides overrides;
  overrides.episodes = o.episodes;
  const Plan plan = make_training_plan(c, overrides, command_line, SumoTraffic::version());
  const ExperimentConfig& x = plan.config;
  TrainingOptions opt;
  opt.restart = o.restart;
  opt.make_traffic = make_sumo_traffic;
  if (!o.quiet) {
    std::fprintf(stderr, "ecosim train: %s, %d episodes (seed %llu), curves in %s\n",
                 c.name.c_str(), x.episodes, static_cast<unsigned long long>(x.seed),
                 x.out.c_str());
  }
  // The progress line and Ctrl-C of every long job (cli/job_progress.hpp); the training counts
  // the episodes of its checkpoint as done.
  TrainingSummary s;
  run_with_progress(
      x.episodes, !o.quiet,
      [&](const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
        opt.progress = [&progress](int done, int) { progress(done); };
        opt.interrupt = stop;
        s = train(plan, c, opt);
        return true;
      },
      "training " + c.name);
  if (s.interrupted) {
    std::fprintf(stderr,
                 "ecosim train: interrupted; checkpoint at episode %d of %d in %s; run the same "
                 "command again to continue\n",
                 s.checkpoint_episodes, s.episodes, c.checkpoint.c_str());
    return 130;
  }
  if (!o.quiet) {
    std::printf("policy       %s: %s\n", c.name.c_str(), c.policy_out.c_str());
    std::printf("episodes     %d (%d in this call%s), %llu steps\n", s.episodes,
                s.episodes_this_call, s.resumed ? ", resumed from the checkpoint" : "",
                static_cast<unsigned long long>(s.steps));
    std::printf("wall time    %.1f s, %.0f steps/s\n", s.wall_s,
                s.wall_s > 0 ? static_cast<double>(s.steps_this_call) / s.wall_s : 0.0);
    std::printf("states       %zu visited, %zu kept (visited >= %d times; the rest use level-0)\n",
                s.states_visited, s.states_kept, c.min_visits);
    std::printf("avg reward   %.4f\n", s.average_reward);
    std::printf("curves       %s (run %lld, table training_blocks)\n", x.out.c_str(),
                static_cast<long long>(s.run_id));
  }
  return 0;
}

}  // namespace

std::function<int()> add_train_command(CLI::App& app, const std::string& command_line) {
  auto o = std::make_shared<TrainCliOptions>();
  CLI::App* cmd = add_command(
      app, "train",
      "Train a policy with the Jaakkola algorithm (Algorithm 1) and write a policy file",
      "CONFIG is an experiment configuration with a `training` section (docs/training.md; the "
      "shipped ones are in policies/). A checkpoint is written every training.checkpoint_episodes "
      "episodes; running the same command again resumes from it and gives the same policy as an "
      "uninterrupted run. Ctrl-C or SIGTERM stops at the end of the learning-curve block in "
      "progress with a checkpoint there (exit 130); a second signal stops at once.");
  add_input_file(cmd, "CONFIG", o->config, "Training configuration YAML");
  add_episodes_option(cmd, o->episodes, "Training episodes (episodes)");
  cmd->add_flag("--restart", o->restart, "Ignore an existing checkpoint and train from scratch");
  add_set_option(cmd, o->sets);
  add_quiet_flag(cmd, o->quiet);
  return [o, command_line]() { return execute(*o, command_line); };
}

}  // namespace ecosim
