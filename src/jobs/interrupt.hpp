#pragma once
// Ctrl-C or SIGTERM during a long job: the first signal sets a flag that the episode loop reads
// between episodes, so that the job stops after the episodes in progress and stores only whole
// ones (a training stops at its next learning-curve block and checkpoints). A second signal
// exits at once with 130: whatever was stored is whole (every write is one transaction), only
// the work since is lost.
#include <atomic>
#include <csignal>

namespace ecosim {

class InterruptFlag {
 public:
  InterruptFlag();   // installs the handler (one flag at a time per process)
  ~InterruptFlag();  // restores the previous handler
  InterruptFlag(const InterruptFlag&) = delete;
  const std::atomic<bool>* flag() const;
  bool raised() const { return flag()->load(); }

 private:
  void (*previous_)(int);
  void (*previous_term_)(int);
};

// Whether a flag is installed and raised (for the worker pool, which passes it on to its
// workers: a SIGTERM sent to the parent alone would not reach them).
bool interrupt_requested();
// In a worker process: a second signal (Ctrl-C reaches the whole process group, then the parent
// passes it on) only stops after the episodes in progress, like the first.
void interrupt_as_worker();

}  // namespace ecosim
