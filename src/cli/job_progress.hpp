#pragma once
// A long job as `run` and `eval` show it: a progress line over its episodes, and Ctrl-C (SIGINT)
// turned into a stop between episodes.
#include <atomic>
#include <functional>
#include <string>

#include "jobs/distributed.hpp"
#include "jobs/episode_job.hpp"

namespace ecosim {

struct JobEnd {
  bool ok = true;            // false if a worker failed
  bool interrupted = false;  // Ctrl-C stopped it before the end
};

// Runs `work(progress, stop)`: `progress(n)` is told how many of `total` are done, `stop` becomes
// true on Ctrl-C; `work` returns false if a worker failed. `what` labels the line.
JobEnd run_with_progress(int total, bool show,
                         const std::function<bool(const std::function<void(int)>& progress,
                                                  const std::atomic<bool>* stop)>& work,
                         const std::string& what = "episodes");

// What a command returns after its job: throws Error if a worker failed (the episodes it finished
// are stored); after Ctrl-C says on stderr how many of `total` episodes are stored and returns 130;
// else 0.
int job_exit_code(const JobEnd& end, const char* command, long long stored, long long total);

// Runs a job (`run`'s or `eval`'s) on SUMO with a progress line and Ctrl-C: over the ranks of an
// MPI job if `ranks` is given (this is rank 0), else on `workers` processes of this machine.
JobEnd run_with_progress(EpisodeJob& job, int total, bool show, int workers,
                         DistributedRanks* ranks);

}  // namespace ecosim
