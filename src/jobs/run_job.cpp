#include "jobs/run_job.hpp"

#include "episode/episode_loop.hpp"
#include "experiment/episode_setup.hpp"
#include "jobs/worker_pool.hpp"
#include "results/episode_results.hpp"
#include "results/results_sink.hpp"
#include "sumo/sumo_traffic.hpp"
#include "util/utc_time.hpp"

namespace ecosim {
namespace {

// One worker's share: its own traffic, database connection and ego driver.
void run_share(const Plan& plan, std::int64_t run_id, const std::vector<int>& share,
               const TrafficFactory& make_traffic, const std::function<void(int)>& progress,
               const std::atomic<bool>* stop) {
  const EpisodeWork work = run_episode_work(plan, make_traffic);
  const std::unique_ptr<Traffic> traffic = work.make_traffic();
  SqliteDb db = SqliteDb::open_for_writing(plan.config.out);
  ProgressSink counter(progress);
  const std::vector<std::int64_t> run_of_group{run_id};
  DatabaseSinks sinks(db, &run_of_group, &counter);
  work.run(*traffic, 0, share, sinks, stop);
}

}  // namespace

EpisodeWork run_episode_work(const Plan& plan, const TrafficFactory& make_traffic) {
  auto ego = std::shared_ptr<Driver>(make_ego_driver(plan));
  EpisodeWork w;
  w.make_traffic = [&plan, make_traffic] { return make_traffic(traffic_request(plan)); };
  w.run = [&plan, ego](Traffic& traffic, int group, const std::vector<int>& episodes,
                       GroupSinks& sinks, const std::atomic<bool>* stop) {
    run_episodes(traffic, plan, *ego, episodes, sinks.of_group(group, plan), stop);
  };
  return w;
}

void check_scenario(const Plan& plan) {
  const std::unique_ptr<Traffic> t = make_sumo_traffic(traffic_request(plan));
  check_ring_capacity(plan.config, t->road(), t->vehicle_length_m());
}

RunJob::RunJob(const Plan& plan, std::pair<int, int> shard)
    : plan_(plan), db_(SqliteDb::open_for_writing(plan.config.out)) {
  const RunHandle h = open_run(db_, plan.run);
  run_id_ = h.run_id;
  claim_ = std::make_unique<RunClaim>(plan.config.out, "run " + std::to_string(run_id_), shard);
  resumed_ = h.resumed;
  const auto [i, n] = shard;
  for (int k = 0; k < plan.config.episodes; ++k) {
    if (k % n == i && !h.episodes_done.count(k)) todo_.push_back(k);
  }
  if (resumed_ && !todo_.empty()) mark_run_unfinished(db_, run_id_);
}

bool RunJob::execute(int workers, const TrafficFactory& make_traffic,
                     const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
  if (workers <= 1 || todo_.size() <= 1) {
    run_share(plan_, run_id_, todo_, make_traffic, progress, stop);
    return true;
  }
  return run_in_workers(
      workers, todo_,
      [&](const std::vector<int>& share, const std::function<void(int)>& report) {
        run_share(plan_, run_id_, share, make_traffic, report, stop);
      },
      progress);
}

void RunJob::execute_distributed(DistributedRanks& ranks, const TrafficFactory& make_traffic,
                                 const std::function<void(int)>& progress,
                                 const std::atomic<bool>* stop) {
  EpisodeItems items;
  for (int k : todo_) items.emplace_back(0, k);
  ranks.serve(items, run_episode_work(plan_, make_traffic), db_, {run_id_}, progress, stop);
}

std::int64_t RunJob::finish() {
  const std::int64_t have = stored_episodes(db_, run_id_);
  if (have >= plan_.config.episodes) finish_run(db_, run_id_, utc_now_iso8601());
  return have;
}

}  // namespace ecosim
