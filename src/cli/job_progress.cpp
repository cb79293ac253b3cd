#include "cli/job_progress.hpp"

#include "cli/progress.hpp"
#include "jobs/interrupt.hpp"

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

}  // namespace ecosim
