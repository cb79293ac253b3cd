#include "eval/eval_job.hpp"

#include <algorithm>
#include <memory>
#include <set>

#include "episode/episode_loop.hpp"
#include "jobs/worker_pool.hpp"
#include "results/episode_results.hpp"
#include "results/results_schema.hpp"
#include "results/results_sink.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"
#include "util/utc_time.hpp"

namespace ecosim {
namespace {

template <class T>
const T& named(const std::vector<T>& v, const std::string& name) {
  for (const T& x : v) {
    if (x.name == name) return x;
  }
  throw Error("internal: no campaign entry named " + name);
}

}  // namespace

EvalSettings eval_settings(const Campaign& c, const EvalOptions& o) {
  EvalSettings s{o.out ? *o.out : c.out, o.record ? *o.record : c.record_steps,
                 o.episodes_per_cell ? *o.episodes_per_cell : c.episodes_per_cell, o.command_line,
                 o.sumo_version};
  if (s.out.empty()) {
    throw InputError(c.file.string() +
                     ": record.out: expected a results database (or --out FILE), found none");
  }
  return s;
}

Plan make_cell_plan(const Campaign& c, const CampaignCell& cell, const EvalSettings& s,
                    InputCache* inputs) {
  ExperimentConfig x = c.base;
  x.seed = cell_seed(c.seed, cell.cars);
  x.episodes = s.episodes;
  x.episode_steps = c.episode_steps;
  x.cars_min = x.cars_max = cell.cars;
  const CampaignEnvironment& env = named(c.environments, cell.environment);
  x.mix = env.mix;
  x.level_policy = env.policies;
  x.ego_policy = named(c.policies, cell.policy).spec;
  x.ego_addon = named(c.policies, cell.policy).addon;
  x.soc_start_min_pct = c.soc_start_min_pct;
  x.soc_start_max_pct = c.soc_start_max_pct;
  x.record_steps = s.record;
  x.out = s.out;
  PlanRequest r;
  r.kind = RunKind::Eval;
  r.config = std::move(x);
  r.config_role = "experiment";
  r.vehicle_streams = true;
  r.command_line = s.command_line;
  r.sumo_version = s.sumo_version;
  r.inputs = inputs;
  return make_plan(std::move(r));
}

EvalJob::EvalJob(const Campaign& campaign, const EvalOptions& options)
    : campaign_(campaign),
      settings_(eval_settings(campaign, options)),
      db_(SqliteDb::open_for_writing(settings_.out)) {
  // Every plan first: a bad policy or scenario stops the command before any row is written.
  std::vector<RunRecord> runs;
  for (const CampaignCell& cell : campaign.cells) {
    runs.push_back(make_cell_plan(campaign, cell, settings_, inputs_.get()).run);
  }
  CampaignRow row;
  row.name = campaign.name;
  row.campaign_key = campaign_key(campaign);
  row.file = campaign.file.string();
  row.file_text = read_text_file(campaign.file);
  row.command_line = settings_.command_line;
  row.episodes_per_cell = settings_.episodes;
  row.started_at = utc_now_iso8601();
  ensure_results_schema(db_);
  campaign_id_ = open_campaign(db_, row);
  claim_ = std::make_unique<RunClaim>(settings_.out, "campaign " + std::to_string(campaign_id_),
                                      options.shard);
  const auto [shard, shards] = options.shard;
  std::set<std::int64_t> planned_runs;
  for (std::size_t i = 0; i < campaign.cells.size(); ++i) {
    const RunHandle h = open_run(db_, runs[i]);
    const CampaignCell& cell = campaign.cells[i];
    record_campaign_cell(db_, campaign_id_, static_cast<int>(i), cell.policy, cell.environment,
                         cell.cars, h.run_id, settings_.episodes);
    run_of_cell_.push_back(h.run_id);
    // Two cells that run the same (the same policy under two names, or two environments with the
    // same mix and policies) are one run: its episodes are done once, for the first of them.
    if (!planned_runs.insert(h.run_id).second) continue;
    resumed_ = resumed_ || h.resumed;
    bool todo = false;
    for (int k = 0; k < settings_.episodes; ++k) {
      if (k % shards == shard && !h.episodes_done.count(k)) {
        if (!todo) {
          run_claims_.push_back(std::make_unique<RunClaim>(
              settings_.out, "run " + std::to_string(h.run_id), options.shard));
        }
        items_.emplace_back(static_cast<int>(i), k);
        todo = true;
      }
    }
    if (h.resumed && todo) mark_run_unfinished(db_, h.run_id);
  }
  if (!items_.empty()) set_campaign_finished(db_, campaign_id_, std::nullopt);
}

EpisodeWork eval_episode_work(const Campaign& c, const EvalSettings& s,
                              const TrafficFactory& make_traffic,
                              std::shared_ptr<InputCache> inputs) {
  if (!inputs) inputs = std::make_shared<InputCache>();
  // The plan and ego driver of the last group run, kept while its episodes come in a row.
  struct Current {
    int group = -1;
    std::unique_ptr<Plan> plan;
    std::unique_ptr<Driver> ego;
  };
  auto cur = std::make_shared<Current>();
  EpisodeWork w;
  w.make_traffic = [&c, make_traffic] {
    // One simulator for every cell, started with the campaign's seed whatever the cell: the
    // scenario, route length and lane changes are the campaign's, the same in every cell.
    ExperimentConfig x = c.base;
    x.seed = c.seed;
    x.episode_steps = c.episode_steps;
    return make_traffic(traffic_request(x));
  };
  w.run = [&c, s, cur, inputs](Traffic& traffic, int group, const std::vector<int>& eps,
                               GroupSinks& sinks, const std::atomic<bool>* stop) {
    if (cur->group != group) {
      cur->plan = std::make_unique<Plan>(
          make_cell_plan(c, c.cells[static_cast<std::size_t>(group)], s, inputs.get()));
      cur->ego = make_ego_driver(*cur->plan);
      cur->group = group;
    }
    run_episodes(traffic, *cur->plan, *cur->ego, eps, sinks.of_group(group, *cur->plan), stop);
  };
  return w;
}

void EvalJob::run_share(const std::vector<int>& share, const TrafficFactory& make_traffic,
                        const std::function<void(int)>& progress,
                        const std::atomic<bool>* stop) const {
  if (share.empty()) return;
  EpisodeItems items;
  for (int j : share) items.push_back(items_[static_cast<std::size_t>(j)]);
  const EpisodeWork work = eval_episode_work(campaign_, settings_, make_traffic, inputs_);
  SqliteDb db = SqliteDb::open_for_writing(settings_.out);
  const std::unique_ptr<Traffic> traffic = work.make_traffic();
  ProgressSink counter(progress);
  DatabaseSinks sinks(db, &run_of_cell_, &counter);
  run_episode_items(work, *traffic, items, sinks, stop);
}

void EvalJob::execute_distributed(DistributedRanks& ranks, const TrafficFactory& make_traffic,
                                  const std::function<void(int)>& progress,
                                  const std::atomic<bool>* stop) {
  ranks.serve(items_, eval_episode_work(campaign_, settings_, make_traffic, inputs_), db_,
              run_of_cell_, progress, stop);
}

bool EvalJob::execute(int workers, const TrafficFactory& make_traffic,
                      const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
  std::vector<int> all(items_.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  if (workers <= 1 || all.size() <= 1) {
    run_share(all, make_traffic, progress, stop);
    return true;
  }
  return run_in_workers(
      workers, all,
      [&](const std::vector<int>& share, const std::function<void(int)>& report) {
        run_share(share, make_traffic, report, stop);
      },
      progress);
}

std::int64_t EvalJob::finish() {
  bool all = true;
  const std::string now = utc_now_iso8601();
  for (std::int64_t run : run_of_cell_) {
    if (stored_episodes(db_, run) >= settings_.episodes) {
      finish_run(db_, run, now);
    } else {
      all = false;
    }
  }
  if (all) set_campaign_finished(db_, campaign_id_, now);
  return campaign_episodes_stored(db_, campaign_id_);
}

}  // namespace ecosim
