#pragma once
// A long job as `run` and `eval` show it: a progress line over its episodes, and Ctrl-C (SIGINT)
// turned into a stop between episodes.
#include <atomic>
#include <functional>

namespace ecosim {

struct JobEnd {
  bool ok = true;            // false if a worker failed
  bool interrupted = false;  // Ctrl-C stopped it before the end
};

// Runs `work(progress, stop)`: `progress(n)` is told how many of `total` are done, `stop` becomes
// true on Ctrl-C; `work` returns false if a worker failed.
JobEnd run_with_progress(int total, bool show,
                         const std::function<bool(const std::function<void(int)>& progress,
                                                  const std::atomic<bool>* stop)>& work);

}  // namespace ecosim
