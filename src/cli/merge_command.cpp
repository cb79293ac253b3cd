#include "cli/merge_command.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_options.hpp"
#include "results/merge_results.hpp"

namespace ecosim {
namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> inputs;
  bool quiet = false;
};

int execute(const MergeOptions& o) {
  std::vector<std::filesystem::path> in(o.inputs.begin(), o.inputs.end());
  const MergeSummary s = merge_results(o.out, in);
  if (!o.quiet) {
    std::printf(
        "merged %zu database%s into %s: %lld episodes; %lld runs added, %lld continued; "
        "%lld campaigns added\n",
        in.size(), in.size() == 1 ? "" : "s", o.out.c_str(), static_cast<long long>(s.episodes),
        static_cast<long long>(s.runs_added), static_cast<long long>(s.runs_continued),
        static_cast<long long>(s.campaigns));
  }
  return 0;
}

}  // namespace

std::function<int()> add_merge_command(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = add_command(
      app, "merge", "Join the databases of the shards of one run or eval command into one",
      "For `--shard I/N` runs on several machines (e.g. a Slurm job array): OUT gets every run, "
      "episode, per-step row, collision and campaign of the inputs, with the same tables as one "
      "process would have written (run ids aside). Inputs from different configurations, seeds, "
      "campaigns or input files, an episode in two inputs, and trainings are refused before "
      "anything is written (exit 2); the merge is one transaction.");
  cmd->add_option("OUT", o->out, "The merged results database (created if missing)")->required();
  cmd->add_option("IN", o->inputs, "Shard databases")->required()->check(CLI::ExistingFile);
  add_quiet_flag(cmd, o->quiet);
  return [o]() { return execute(*o); };
}

}  // namespace ecosim
