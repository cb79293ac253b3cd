#include "cli/job_progress.hpp"

#include "cli/progress.hpp"
#include "jobs/interrupt.hpp"
#include "sumo/sumo_traffic.hpp"

namespace ecosim {

JobEnd run_with_progress(
    int total, bool show,
    const std::function<bool(const std::function<void(int)>&, const std::atomic<bool>*)>& work) {
  Progress progress("episodes", total, show);
  JobEnd end;
  {
    const InterruptFlag interrupt;
    end.ok = work([&progress](int done) { progress.update(done); }, interrupt.flag());
    end.interrupted = interrupt.raised();
  }
  progress.finish();
  return end;
}

JobEnd run_job(EpisodeJob& job, int total, bool show, int workers, DistributedRanks* ranks) {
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
