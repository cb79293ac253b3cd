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

std::filesystem::path out_of(const Campaign& c, const EvalOptions& o) {
  const std::filesystem::path p = o.out ? *o.out : c.out;
  if (p.empty()) {
    throw InputError(c.file.string() +
                     ": record.out: expected a results database (or --out FILE), found none");
  }
  return p;
}

class CountingSink final : public EpisodeSink {
 public:
  explicit CountingSink(const std::function<void(int)>& progress, int& done)
      : progress_(progress), done_(done) {}
  void on_episode(const EpisodeResult&) override {
    if (progress_) progress_(++done_);
  }

 private:
  const std::function<void(int)>& progress_;
  int& done_;
};

}  // namespace

Plan make_cell_plan(const Campaign& c, const CampaignCell& cell, int episodes,
                    const std::filesystem::path& out, RecordSteps record,
                    const std::string& command_line) {
  ExperimentConfig x = c.base;
  x.seed = cell_seed(c.seed, cell.cars);
  x.episodes = episodes;
  x.episode_steps = c.episode_steps;
  x.cars_min = x.cars_max = cell.cars;
  const CampaignEnvironment& env = named(c.environments, cell.environment);
  x.mix = env.mix;
  x.level_policy = env.policies;
  x.ego_policy = named(c.policies, cell.policy).spec;
  x.soc_start_min_pct = c.soc_start_min_pct;
  x.soc_start_max_pct = c.soc_start_max_pct;
  x.record_steps = record;
  x.out = out;
  PlanRequest r;
  r.kind = "eval";
  r.config = std::move(x);
  r.config_role = "experiment";
  r.vehicle_streams = true;
  r.command_line = command_line;
  return make_plan(std::move(r));
}

EvalJob::EvalJob(const Campaign& campaign, const EvalOptions& options)
    : campaign_(campaign),
      options_(options),
      out_(out_of(campaign, options)),
      record_(options.record ? *options.record : campaign.record_steps),
      episodes_(options.episodes_per_cell ? *options.episodes_per_cell
                                          : campaign.episodes_per_cell),
      db_(SqliteDb::open_for_writing(out_)) {
  // Every plan first: a bad policy or scenario stops the command before any row is written.
  std::vector<RunRecord> runs;
  for (const CampaignCell& cell : campaign.cells) {
    runs.push_back(
        make_cell_plan(campaign, cell, episodes_, out_, record_, options.command_line).run);
  }
  CampaignRow row;
  row.name = campaign.name;
  row.campaign_key = campaign_key(campaign);
  row.file = campaign.file.string();
  row.file_text = read_text_file(campaign.file);
  row.command_line = options.command_line;
  row.episodes_per_cell = episodes_;
  row.started_at = utc_now_iso8601();
  ensure_results_schema(db_);
  campaign_id_ = open_campaign(db_, row);
  const auto [shard, shards] = options.shard;
  std::set<std::int64_t> planned_runs;
  for (std::size_t i = 0; i < campaign.cells.size(); ++i) {
    const RunHandle h = open_run(db_, runs[i]);
    const CampaignCell& cell = campaign.cells[i];
    record_campaign_cell(db_, campaign_id_, static_cast<int>(i), cell.policy, cell.environment,
                         cell.cars, h.run_id, episodes_);
    cells_.push_back({cell, h.run_id});
    // Two cells that run the same (the same policy under two names, or two environments with the
    // same mix and policies) are one run: its episodes are done once, for the first of them.
    if (!planned_runs.insert(h.run_id).second) continue;
    resumed_ = resumed_ || h.resumed;
    bool todo = false;
    for (int k = 0; k < episodes_; ++k) {
      if (k % shards == shard && !h.episodes_done.count(k)) {
        items_.push_back({i, k});
        todo = true;
      }
    }
    if (h.resumed && todo) mark_run_unfinished(db_, h.run_id);
  }
  if (!items_.empty()) set_campaign_finished(db_, campaign_id_, std::nullopt);
  stored_before_ = campaign_episodes_stored(db_, campaign_id_);
}

EpisodeWork eval_episode_work(const Campaign& c, const EvalOptions& o,
                              const TrafficFactory& make_traffic) {
  const std::filesystem::path out = out_of(c, o);
  const RecordSteps record = o.record ? *o.record : c.record_steps;
  const int episodes = o.episodes_per_cell ? *o.episodes_per_cell : c.episodes_per_cell;
  // The plan and ego driver of the last group run, kept while its episodes come in a row.
  struct Current {
    int group = -1;
    std::unique_ptr<Plan> plan;
    std::unique_ptr<Driver> ego;
  };
  auto cur = std::make_shared<Current>();
  EpisodeWork w;
  w.make_traffic = [&c, o, make_traffic, out, record, episodes] {
    // One simulator for every cell, started with the campaign's seed whatever the cell.
    Plan first = make_cell_plan(c, c.cells.front(), episodes, out, record, o.command_line);
    first.config.seed = c.seed;
    return make_traffic(first);
  };
  w.run = [&c, o, out, record, episodes, cur](
              Traffic& traffic, int group, const std::vector<int>& eps, SqliteDb& db,
              std::int64_t run_id, EpisodeSink* extra, const std::atomic<bool>* stop) {
    if (cur->group != group) {
      cur->plan = std::make_unique<Plan>(make_cell_plan(c, c.cells[static_cast<std::size_t>(group)],
                                                        episodes, out, record, o.command_line));
      cur->ego = make_ego_driver(*cur->plan);
      cur->group = group;
    }
    ResultsSink results(db, run_id, *cur->plan);
    std::vector<EpisodeSink*> sinks{&results};
    if (extra != nullptr) sinks.push_back(extra);
    SinkList all(sinks);
    run_episodes(traffic, *cur->plan, *cur->ego, eps, all, stop);
  };
  return w;
}

void EvalJob::run_share(const std::vector<int>& share, const TrafficFactory& make_traffic,
                        const std::function<void(int)>& progress,
                        const std::atomic<bool>* stop) const {
  if (share.empty()) return;
  const EpisodeWork work = eval_episode_work(campaign_, options_, make_traffic);
  SqliteDb db = SqliteDb::open_for_writing(out_);
  const std::unique_ptr<Traffic> traffic = work.make_traffic();
  int done = 0;
  CountingSink counter(progress, done);
  for (std::size_t j = 0; j < share.size();) {
    if (stop != nullptr && stop->load()) return;
    // The items of one cell are consecutive in every share.
    const std::size_t c = items_[static_cast<std::size_t>(share[j])].cell;
    std::vector<int> episodes;
    for (; j < share.size() && items_[static_cast<std::size_t>(share[j])].cell == c; ++j) {
      episodes.push_back(items_[static_cast<std::size_t>(share[j])].episode);
    }
    work.run(*traffic, static_cast<int>(c), episodes, db, cells_[c].run_id, &counter, stop);
  }
}

void EvalJob::execute_distributed(DistributedRanks& ranks, const TrafficFactory& make_traffic,
                                  const std::function<void(int)>& progress,
                                  const std::atomic<bool>* stop) {
  EpisodeItems items;
  for (const Item& i : items_) items.emplace_back(static_cast<int>(i.cell), i.episode);
  std::vector<std::int64_t> run_of_group;
  for (const Cell& c : cells_) run_of_group.push_back(c.run_id);
  ranks.serve(items, eval_episode_work(campaign_, options_, make_traffic), db_, run_of_group,
              progress, stop);
}

bool EvalJob::execute(int workers, const TrafficFactory& make_traffic,
                      const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
  std::vector<int> all(items_.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  if (workers <= 1 || all.size() <= 1) {
    run_share(all, make_traffic, progress, stop);
    return true;
  }
  const auto poll = [&] {
    if (progress) {
      progress(static_cast<int>(campaign_episodes_stored(db_, campaign_id_) - stored_before_));
    }
  };
  return run_in_workers(
      workers, all,
      [&](const std::vector<int>& share) { run_share(share, make_traffic, nullptr, stop); }, poll);
}

std::int64_t EvalJob::finish() {
  bool all = true;
  const std::string now = utc_now_iso8601();
  for (const Cell& c : cells_) {
    if (stored_episodes(db_, c.run_id) >= episodes_) {
      finish_run(db_, c.run_id, now);
    } else {
      all = false;
    }
  }
  if (all) set_campaign_finished(db_, campaign_id_, now);
  return campaign_episodes_stored(db_, campaign_id_);
}

}  // namespace ecosim
