#pragma once
// What `run` and `eval` have in common once their run rows are open: a list of episodes to do,
// run on worker processes of this machine or over the ranks of an MPI job, each episode stored as
// it finishes. The command line's progress display and Ctrl-C handling (cli/job_progress.hpp)
// drive any job through this interface.
#include <atomic>
#include <functional>

#include "jobs/distributed.hpp"
#include "traffic/traffic.hpp"

namespace ecosim {

class EpisodeJob {
 public:
  virtual ~EpisodeJob() = default;
  // Runs the episodes to do on `workers` processes; `progress(n)` is told how many are done.
  // Stops between episodes once `*stop` is true. Returns false if a worker failed.
  virtual bool execute(int workers, const TrafficFactory& make_traffic,
                       const std::function<void(int done)>& progress,
                       const std::atomic<bool>* stop) = 0;
  // The same over the ranks of an MPI job (this is rank 0, which owns the database).
  virtual void execute_distributed(DistributedRanks& ranks, const TrafficFactory& make_traffic,
                                   const std::function<void(int done)>& progress,
                                   const std::atomic<bool>* stop) = 0;
};

}  // namespace ecosim
