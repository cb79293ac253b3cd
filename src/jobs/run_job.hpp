#pragma once
// The job of `ecosim run`: the plan's episodes (those of this shard not yet stored) on one or more
// worker processes, each episode into the results database as it finishes.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "jobs/distributed.hpp"
#include "jobs/episode_job.hpp"
#include "plan/plan.hpp"
#include "results/run_claim.hpp"
#include "results/run_summary.hpp"
#include "results/sqlite_db.hpp"
#include "traffic/traffic.hpp"

namespace ecosim {

// Starts SUMO on the plan's scenario and stops it again (about 0.1 s): a scenario SUMO cannot
// load, one that is not a 3-lane ring with the two vehicle types, or one too short for the
// largest n_c (check_ring_capacity), fails here with exit 2,
// before the command writes a run row (issue 12: bad scenarios left empty unfinished runs).
void check_scenario(const Plan& plan);

// How any process runs the plan's episodes (one group, 0); needs no database.
EpisodeWork run_episode_work(const Plan& plan, const TrafficFactory& make_traffic);

class RunJob final : public EpisodeJob {
 public:
  // Opens (or creates) the results database and finds or inserts the run; lists the episodes
  // k < episodes with k mod n == i (shard i/n) that are not stored yet.
  RunJob(const Plan& plan, std::pair<int, int> shard);

  std::int64_t run_id() const { return run_id_; }
  bool resumed() const { return resumed_; }
  const std::vector<int>& todo() const { return todo_; }

  bool execute(int workers, const TrafficFactory& make_traffic,
               const std::function<void(int done)>& progress,
               const std::atomic<bool>* stop) override;
  void execute_distributed(DistributedRanks& ranks, const TrafficFactory& make_traffic,
                           const std::function<void(int done)>& progress,
                           const std::atomic<bool>* stop) override;
  // Marks the run finished if all its episodes are stored; returns how many are.
  std::int64_t finish();
  RunSummary summary() { return read_run_summary(db_, run_id_); }

 private:
  const Plan& plan_;
  SqliteDb db_;
  std::unique_ptr<RunClaim> claim_;  // held while this process may write the run
  std::int64_t run_id_ = 0;
  bool resumed_ = false;
  std::vector<int> todo_;
};

}  // namespace ecosim
