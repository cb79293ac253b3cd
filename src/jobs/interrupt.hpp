#pragma once
// Ctrl-C during a long job: the first SIGINT sets a flag that the episode loop reads between
// episodes, so that the job stops after the episodes in progress and stores only whole ones.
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
};

}  // namespace ecosim
