#include "cli/eval_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>

#include "cli/command_options.hpp"
#include "cli/job_progress.hpp"
#include "eval/campaign.hpp"
#include "eval/eval_job.hpp"
#include "eval/gates.hpp"
#include "experiment/episode_setup.hpp"
#include "jobs/distributed.hpp"
#include "plan/command_inputs.hpp"
#include "plan/run_record.hpp"
#include "sumo/sumo_traffic.hpp"
#include "util/errors.hpp"
#include "util/number_text.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

// Exit code of `eval --check` when a check fails (0 success, 1 failure, 2 bad input, 130 Ctrl-C).
constexpr int kCheckFailed = 3;

struct EvalCliOptions {
  std::string campaign;
  std::optional<int> episodes_per_cell;
  std::string out;
  std::string record;
  int workers = 1;
  std::string shard;
  bool check = false;
  std::string junit;
  bool quiet = false;
};

std::string pm(double x, double half, const char* format) {
  char b[48];
  if (!std::isfinite(x)) return "-";
  std::snprintf(b, sizeof b, format, x, std::isfinite(half) ? half : 0.0);
  return b;
}

void print_metrics(const std::vector<CellMetrics>& cells) {
  std::printf("%-14s %-10s %4s %8s %22s %9s %14s %16s %16s\n", "policy", "traffic", "n_c",
              "episodes", "collision % [95 %]", "filtered", "lane changes", "MPGe", "speed m/s");
  for (const CellMetrics& m : cells) {
    char rate[40];
    std::snprintf(rate, sizeof rate, "%.1f [%.1f, %.1f]", m.collision_rate_pct,
                  m.collision_rate_lo_pct, m.collision_rate_hi_pct);
    std::printf("%-14s %-10s %4d %8lld %22s %8.1f%% %14s %16s %16s\n", m.policy.c_str(),
                m.environment.c_str(), m.cars, static_cast<long long>(m.episodes), rate,
                m.collision_rate_filtered_pct,
                pm(m.lane_changes, m.lane_changes_half, "%.2f +- %.2f").c_str(),
                pm(m.mpge, m.mpge_half, "%.1f +- %.1f").c_str(),
                pm(m.mean_speed_mps, m.mean_speed_half, "%.2f +- %.2f").c_str());
  }
  long long cut = 0, cars_cut = 0, violations = 0;
  for (const CellMetrics& m : cells) {
    cut += m.limit_cut_steps;
    cars_cut += m.cars_limit_cut_steps;
    violations += m.balance_violations;
  }
  std::printf(
      "traction limit: %lld ego steps and %lld car steps cut; energy balance: %lld violating "
      "vehicle-steps\n",
      cut, cars_cut, violations);
}

// --check on a campaign without checks is bad input, found before any work.
void require_checks(const Campaign& campaign) {
  if (campaign.checks.empty()) {
    throw InputError(campaign.file.string() +
                     ": checks: expected at least one check for --check, found none");
  }
}

int run_checks(const Campaign& campaign, const std::vector<CellMetrics>& cells,
               const std::filesystem::path& junit) {
  std::vector<CheckResult> results = evaluate_checks(campaign.checks, cells);
  results.push_back(energy_balance_check(cells));
  int failed = 0;
  for (const CheckResult& r : results) {
    std::printf("check: %s\n", r.message.c_str());
    failed += r.passed ? 0 : 1;
  }
  std::ofstream f(junit);
  f << junit_xml("ecosim eval " + campaign.name, results);
  f.close();
  if (!f) throw Error(junit.string() + ": cannot write the JUnit report");
  std::printf("checks: %zu passed, %d failed (JUnit report: %s)\n", results.size() - failed, failed,
              junit.c_str());
  return failed > 0 ? kCheckFailed : 0;
}

// What eval writes: the results database and, with --check, the JUnit report.
std::vector<NamedFile> eval_outputs(const Campaign& campaign, const EvalOptions& opts,
                                    const EvalCliOptions& o) {
  const std::filesystem::path out = eval_settings(campaign, opts).out;
  std::vector<NamedFile> files = {{o.out.empty() ? "record.out" : "--out", out}};
  if (o.check) {
    files.push_back({"--junit", o.junit.empty()
                                    ? std::filesystem::path(out.string() + ".checks.xml")
                                    : std::filesystem::path(o.junit)});
  }
  return files;
}

// What it reads: the campaign, experiment and scenario files and every policy file it names.
std::vector<NamedFile> campaign_inputs(const Campaign& campaign) {
  std::vector<NamedFile> in = {{"the campaign file", campaign.file},
                               {"experiment", campaign.base.file},
                               {"scenario", campaign.base.sumocfg}};
  const auto add_policy = [&](const std::string& key, const std::string& spec) {
    if (std::filesystem::is_regular_file(spec)) in.push_back({key, spec});
  };
  for (const CampaignPolicy& p : campaign.policies) add_policy("policies." + p.name, p.spec);
  for (const CampaignEnvironment& e : campaign.environments) {
    for (std::size_t k = 0; k < e.policies.size(); ++k) {
      add_policy("environments." + e.name + ".policies.level" + std::to_string(k), e.policies[k]);
    }
  }
  return in;
}

// The scenario loads and every density of the campaign fits on its ring, before any run row or
// episode (issue 19 B: the capacity was checked cell by cell after episodes had run, and the
// message named the experiment file's traffic.cars).
void check_campaign_scenario(const Campaign& campaign, const EvalSettings& settings) {
  const auto densest = std::max_element(
      campaign.cells.begin(), campaign.cells.end(),
      [](const CampaignCell& a, const CampaignCell& b) { return a.cars < b.cars; });
  const Plan plan = make_cell_plan(campaign, *densest, settings);
  const std::unique_ptr<Traffic> traffic = make_sumo_traffic(traffic_request(plan));
  const int capacity =
      ring_capacity(traffic->road(), traffic->vehicle_length_m(), plan.config.initial_min_gap_m);
  if (densest->cars + 1 > capacity) {
    throw InputError(
        campaign.file.string() + ": cars: expected at most " + std::to_string(capacity - 1) +
        " cars (with the ego, " + std::to_string(capacity) +
        " vehicles fit on the ring with bumper gaps of initial_state.min_gap_m = " +
        number_text(plan.config.initial_min_gap_m) + " m), found " + std::to_string(densest->cars));
  }
}

int execute(const EvalCliOptions& o, const std::string& command_line) {
  const Campaign campaign = load_campaign(o.campaign);
  EvalOptions opts;
  opts.episodes_per_cell = o.episodes_per_cell;
  if (!o.out.empty()) opts.out = o.out;
  if (!o.record.empty()) opts.record = o.record == "none" ? RecordSteps::None : RecordSteps::All;
  opts.shard = parse_shard(o.shard);
  opts.command_line = command_line;
  opts.sumo_version = SumoTraffic::version();
  if (o.check) require_checks(campaign);
  DistributedRanks* ranks = distributed_ranks();
  if (ranks != nullptr && ranks->rank() != 0) {
    // Another rank of an MPI job: runs what rank 0 hands out; rank 0 prints and stores.
    ranks->work(eval_episode_work(campaign, eval_settings(campaign, opts), make_sumo_traffic));
    return 0;
  }
  {
    // The campaign's own files and policies, and what a cell reads beside them: the scenario's
    // net and route files, the vehicle and its maps.
    std::vector<NamedFile> inputs = campaign_inputs(campaign);
    for (NamedFile& f : named_inputs(
             make_cell_plan(campaign, campaign.cells.front(), eval_settings(campaign, opts))
                 .run.files)) {
      inputs.push_back(std::move(f));
    }
    check_outputs_distinct(eval_outputs(campaign, opts, o), inputs);
  }
  check_campaign_scenario(campaign, eval_settings(campaign, opts));
  EvalJob job(campaign, opts);
  if (!o.quiet) {
    char where[64];
    std::snprintf(where, sizeof where, ranks != nullptr ? "%d MPI ranks" : "%d worker%s",
                  ranks != nullptr ? ranks->size() : o.workers, o.workers == 1 ? "" : "s");
    std::fprintf(stderr,
                 "ecosim eval: %s, campaign '%s' (%lld)%s: %zu cells x %d episodes, %zu episodes "
                 "to run (seed %llu, %s)\n",
                 job.out().c_str(), campaign.name.c_str(),
                 static_cast<long long>(job.campaign_id()), job.resumed() ? " (continuing)" : "",
                 job.cells(), job.episodes_per_cell(), job.todo(),
                 static_cast<unsigned long long>(campaign.seed), where);
  }
  const JobEnd end =
      run_with_progress(job, static_cast<int>(job.todo()), !o.quiet, o.workers, ranks);
  const std::int64_t have = job.finish();
  const std::vector<CellMetrics> cells = job.metrics();
  if (!o.quiet) {
    print_metrics(cells);
    std::printf("results: %s (campaign %lld; table cell_metrics)\n", job.out().c_str(),
                static_cast<long long>(job.campaign_id()));
  }
  const long long total = static_cast<long long>(job.cells()) * job.episodes_per_cell();
  if (const int code = job_exit_code(end, "eval", have, total); code != 0) return code;
  if (o.check) {
    const std::filesystem::path junit =
        o.junit.empty() ? std::filesystem::path(job.out().string() + ".checks.xml")
                        : std::filesystem::path(o.junit);
    return run_checks(campaign, cells, junit);
  }
  return 0;
}

}  // namespace

std::function<int()> add_eval_command(CLI::App& app, const std::string& command_line) {
  auto o = std::make_shared<EvalCliOptions>();
  CLI::App* cmd = add_command(
      app, "eval",
      "Evaluate policies over a campaign of cells (policy x traffic x n_c), the paper's "
      "Algorithm 2",
      "The campaign file (docs/evaluation.md) names the policies, environments, densities and "
      "episodes per cell. Episode k of every cell at the same n_c draws the same placements, "
      "speeds and SOC, and each vehicle has its own random stream (common random numbers). "
      "Running the same command again adds nothing; after an interruption it runs only the "
      "missing episodes. With --check, the campaign's checks are evaluated: exit code 3 if one "
      "fails, and a JUnit XML report is written.");
  add_input_file(cmd, "CAMPAIGN", o->campaign,
                 "Campaign YAML (e.g. sumo_scenarios/highway3/paper-campaign.yaml)");
  add_whole_option(cmd, "--episodes-per-cell", o->episodes_per_cell, 1, kMaxCount,
                   "Episodes in every cell (episodes_per_cell; the paper's 10,000 by default)");
  cmd->add_option("--out", o->out, "Results database (record.out)");
  cmd->add_option("--record", o->record, "Per-step rows: all or none (record.steps; default none)")
      ->check(CLI::IsMember({"all", "none"}));
  add_whole_option(cmd, "--workers", o->workers, 1, 256,
                   "Processes on this machine, each with its own SUMO (default 1); results do "
                   "not depend on it");
  cmd->add_option(
      "--shard", o->shard,
      "Run only episodes k with k mod N == I (I/N) of every cell, for several machines");
  cmd->add_flag("--check", o->check,
                "Evaluate the campaign's checks after the run: exit 3 if one fails");
  cmd->add_option("--junit", o->junit,
                  "JUnit XML file of the checks (default: the database path + .checks.xml)");
  add_quiet_flag(cmd, o->quiet);
  return [o, command_line]() { return execute(*o, command_line); };
}

}  // namespace ecosim
