#include "cli/job_progress.hpp"

#include <cstdio>

#include "cli/progress.hpp"
#include "jobs/interrupt.hpp"
#include "sumo/sumo_traffic.hpp"
#include "util/errors.hpp"

namespace ecosim {

JobEnd run_with_progress(
    int total, bool show,
    const std::function<bool(const std::function<void(int)>&, const std::atomic<bool>*)>& work,
    const std::string& what) {
  Progress progress(what, total, show);
  JobEnd end;
  {
    const InterruptFlag interrupt;
    end.ok = work([&progress](int done) { progress.update(done); }, interrupt.flag());
    end.interrupted = interrupt.raised();
  }
  progress.finish();
  return end;
}

int job_exit_code(const JobEnd& end, const char* command, long long stored, long long total) {
  if (!end.ok) {
    throw Error("a worker failed; the episodes it finished are stored, rerun to complete");
  }
  if (!end.interrupted) return 0;
  std::fprintf(stderr,
               "ecosim %s: interrupted with %lld of %lld episodes stored; run the same command "
               "again to continue\n",
               command, stored, total);
  return 130;
}

JobEnd run_with_progress(EpisodeJob& job, int total, bool show, int workers,
                         DistributedRanks* ranks) {
  return run_with_progress(
      total, show, [&](const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
        if (ranks != nullptr) {
          job.execute_distributed(*ranks, make_sumo_traffic, progress, stop);
          return true;
        }
        return job.execute(workers, make_sumo_traffic, progress, stop);
      });
}

}  // namespace ecosim
