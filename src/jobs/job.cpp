#include "jobs/job.hpp"

#include <set>

#include "jobs/worker_pool.hpp"
#include "results/episode_results.hpp"
#include "results/results_schema.hpp"
#include "results/results_sink.hpp"
#include "util/errors.hpp"
#include "util/utc_time.hpp"

namespace ecosim {
namespace {

// The sinks of a job whose episodes are counted, not stored (training): only the progress count.
class CountingSinks final : public GroupSinks {
 public:
  explicit CountingSinks(EpisodeSink& counter) : counter_(counter) {}
  EpisodeSink& of_group(int, const Plan&) override { return counter_; }

 private:
  EpisodeSink& counter_;
};

}  // namespace

Job::Job(const JobRequest& r, WorkFactory make_work)
    : out_(r.out),
      episodes_(r.episodes),
      counted_from_(r.counted_from),
      campaign_(r.campaign.has_value()),
      make_work_(std::move(make_work)),
      db_(SqliteDb::open_for_writing(r.out)) {
  if (r.campaign) {
    ensure_results_schema(db_);
    campaign_id_ = open_campaign(db_, *r.campaign);
    claim_ = std::make_unique<RunClaim>(r.out, "campaign " + std::to_string(campaign_id_), r.shard);
  }
  const auto [shard, shards] = r.shard;
  std::set<std::int64_t> planned_runs;
  for (std::size_t g = 0; g < r.runs.size(); ++g) {
    const RunHandle h = open_run(db_, r.runs[g]);
    const int group = static_cast<int>(g);
    if (r.campaign && r.record_cell) r.record_cell(db_, campaign_id_, group, h.run_id);
    run_of_group_.push_back(h.run_id);
    if (!claim_) {
      // A job of one run claims it whatever is left to do (a second `run` of it is refused).
      claim_ = std::make_unique<RunClaim>(r.out, "run " + std::to_string(h.run_id), r.shard);
    }
    // Two groups that run the same (the same policy under two names, or two environments with
    // the same mix and policies) are one run: its episodes are done once, for the first of them.
    if (!planned_runs.insert(h.run_id).second) continue;
    resumed_ = resumed_ || h.resumed;
    const int first = r.counted_from.value_or(0);
    bool todo = false;
    for (int k = first; k < r.episodes; ++k) {
      if (k % shards != shard || (!r.counted_from && h.episodes_done.count(k))) continue;
      if (!todo && (r.campaign || g > 0)) {
        run_claims_.push_back(
            std::make_unique<RunClaim>(r.out, "run " + std::to_string(h.run_id), r.shard));
      }
      items_.emplace_back(group, k);
      todo = true;
    }
    if (h.resumed && todo) mark_run_unfinished(db_, h.run_id);
  }
  if (r.campaign && !items_.empty()) set_campaign_finished(db_, campaign_id_, std::nullopt);
}

void Job::run_share(const std::vector<int>& share, const TrafficFactory& make_traffic,
                    const std::function<void(int)>& progress, const std::atomic<bool>* stop) const {
  if (share.empty()) return;
  EpisodeItems items;
  for (int j : share) items.push_back(items_[static_cast<std::size_t>(j)]);
  // Each worker its own simulator, database connection and ego drivers.
  const EpisodeWork work = make_work_(make_traffic);
  const std::unique_ptr<Traffic> traffic = work.make_traffic();
  ProgressSink counter(progress);
  if (counted_from_) {
    CountingSinks sinks(counter);
    run_episode_items(work, *traffic, items, sinks, stop);
    return;
  }
  SqliteDb db = SqliteDb::open_for_writing(out_);
  DatabaseSinks sinks(db, &run_of_group_, &counter);
  run_episode_items(work, *traffic, items, sinks, stop);
}

bool Job::execute(int workers, const TrafficFactory& make_traffic,
                  const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
  const std::function<void(int)> count = [this, &progress](int done) {
    counted_ = done;
    if (progress) progress(done);
  };
  std::vector<int> all(items_.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  if (workers <= 1 || all.size() <= 1) {
    run_share(all, make_traffic, count, stop);
    return true;
  }
  return run_in_workers(
      workers, all,
      [&](const std::vector<int>& share, const std::function<void(int)>& report) {
        run_share(share, make_traffic, report, stop);
      },
      count);
}

void Job::execute_distributed(DistributedRanks& ranks, const TrafficFactory& make_traffic,
                              const std::function<void(int)>& progress,
                              const std::atomic<bool>* stop) {
  if (counted_from_) {
    throw Error("internal: a job whose episodes are counted, not stored, runs in one process");
  }
  ranks.serve(items_, make_work_(make_traffic), db_, run_of_group_, progress, stop);
}

std::int64_t Job::done_in(std::size_t group) {
  if (counted_from_) return *counted_from_ + counted_;
  return stored_episodes(db_, run_of_group_[group]);
}

std::int64_t Job::finish() {
  bool all = true;
  std::int64_t done = 0;
  std::set<std::int64_t> seen;
  const std::string now = utc_now_iso8601();
  for (std::size_t g = 0; g < run_of_group_.size(); ++g) {
    if (!seen.insert(run_of_group_[g]).second) continue;
    const std::int64_t have = done_in(g);
    done += have;
    if (have >= episodes_) {
      finish_run(db_, run_of_group_[g], now);
    } else {
      all = false;
    }
  }
  if (!campaign_) return done;
  if (all) set_campaign_finished(db_, campaign_id_, now);
  return campaign_episodes_stored(db_, campaign_id_);
}

}  // namespace ecosim
