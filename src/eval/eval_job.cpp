#include "eval/eval_job.hpp"

#include <memory>

#include "episode/episode_loop.hpp"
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

ConfigOverrides cell_overrides(const Campaign& c, const CampaignCell& cell, const EvalSettings& s) {
  const CampaignEnvironment& env = named(c.environments, cell.environment);
  const CampaignPolicy& policy = named(c.policies, cell.policy);
  ConfigOverrides o;
  o.seed = cell_seed(c.seed, cell.cars);
  o.episodes = s.episodes;
  o.episode_steps = c.episode_steps;
  o.cars = std::pair{cell.cars, cell.cars};
  o.mix = env.mix;
  o.level_policies = env.policies;
  o.ego_policy = policy.spec;
  o.ego_addon = policy.addon;
  o.soc_start_pct = std::pair{c.soc_start_min_pct, c.soc_start_max_pct};
  o.record = s.record;
  o.out = s.out;
  return o;
}

Plan make_cell_plan(const Campaign& c, const CampaignCell& cell, const EvalSettings& s,
                    InputCache* inputs) {
  PlanRequest r;
  r.kind = RunKind::Eval;
  r.config = c.base;
  r.config_role = "experiment";
  r.overrides = cell_overrides(c, cell, s);
  r.vehicle_streams = true;
  r.command_line = s.command_line;
  r.sumo_version = s.sumo_version;
  r.inputs = inputs;
  return make_plan(std::move(r));
}

namespace {

// The campaign's groups: one per cell, every plan made first so that a bad policy or scenario
// stops the command before any row is written.
JobRequest eval_request(const Campaign& c, const EvalSettings& s, std::pair<int, int> shard,
                        InputCache* inputs) {
  JobRequest r;
  r.out = s.out;
  r.episodes = s.episodes;
  r.shard = shard;
  for (const CampaignCell& cell : c.cells) {
    r.runs.push_back(make_cell_plan(c, cell, s, inputs).run);
  }
  CampaignRow row;
  row.name = c.name;
  row.campaign_key = campaign_key(c);
  row.file = c.file.string();
  row.file_text = read_text_file(c.file);
  row.command_line = s.command_line;
  row.episodes_per_cell = s.episodes;
  row.started_at = utc_now_iso8601();
  r.campaign = std::move(row);
  r.record_cell = [&c, episodes = s.episodes](SqliteDb& db, std::int64_t campaign, int group,
                                              std::int64_t run) {
    const CampaignCell& cell = c.cells[static_cast<std::size_t>(group)];
    record_campaign_cell(db, campaign, group, cell.policy, cell.environment, cell.cars, run,
                         episodes);
  };
  return r;
}

}  // namespace

EvalJob::EvalJob(const Campaign& campaign, const EvalOptions& options)
    : campaign_(campaign),
      settings_(eval_settings(campaign, options)),
      job_(eval_request(campaign, settings_, options.shard, inputs_.get()),
           [this](const TrafficFactory& make_traffic) {
             return eval_episode_work(campaign_, settings_, make_traffic, inputs_);
           }) {}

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

}  // namespace ecosim
