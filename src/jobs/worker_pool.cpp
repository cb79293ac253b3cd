#include "jobs/worker_pool.hpp"

#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <new>
#include <thread>

#include "jobs/interrupt.hpp"
#include "util/errors.hpp"

namespace ecosim {

namespace {

// One counter per worker in anonymous shared memory, inherited by the forked workers.
class SharedCounters {
 public:
  explicit SharedCounters(int n) : n_(static_cast<std::size_t>(n)) {
    void* p = mmap(nullptr, bytes(), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw Error("cannot map memory for the workers' progress");
    c_ = static_cast<std::atomic<int>*>(p);
    for (std::size_t i = 0; i < n_; ++i) new (&c_[i]) std::atomic<int>(0);
  }
  ~SharedCounters() { munmap(c_, bytes()); }
  SharedCounters(const SharedCounters&) = delete;
  SharedCounters& operator=(const SharedCounters&) = delete;
  void set(int i, int v) { c_[i].store(v, std::memory_order_relaxed); }
  int sum() const {
    int s = 0;
    for (std::size_t i = 0; i < n_; ++i) s += c_[i].load(std::memory_order_relaxed);
    return s;
  }

 private:
  std::size_t bytes() const { return n_ * sizeof(std::atomic<int>); }
  std::size_t n_;
  std::atomic<int>* c_ = nullptr;
};

}  // namespace

bool run_in_workers(
    int workers, const std::vector<int>& todo,
    const std::function<void(const std::vector<int>&, const std::function<void(int)>&)>& work,
    const std::function<void(int)>& progress) {
  SharedCounters done(workers);
  std::vector<pid_t> pids;
  std::fflush(nullptr);
  const pid_t parent = getpid();
  for (int w = 0; w < workers; ++w) {
    std::vector<int> share;
    for (std::size_t j = static_cast<std::size_t>(w); j < todo.size();
         j += static_cast<std::size_t>(workers)) {
      share.push_back(todo[j]);
    }
    const pid_t pid = fork();
    if (pid < 0) throw Error("cannot start worker process");
    if (pid == 0) {
      interrupt_as_worker();
      // A parent killed outright (kill -9) leaves no one to store the job's end or to hear of the
      // workers: they stop after their episodes in progress, as on SIGTERM, instead of writing on
      // as orphans that hold the run's claim.
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) raise(SIGTERM);  // the parent died before prctl
      int code = 0;
      try {
        work(share, [&done, w](int n) { done.set(w, n); });
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ecosim: error: worker %d: %s\n", w, e.what());
        code = 1;
      }
      std::fflush(nullptr);
      _exit(code);
    }
    pids.push_back(pid);
  }
  bool ok = true;
  bool passed_on = false;
  while (!pids.empty()) {
    if (!passed_on && interrupt_requested()) {
      // The workers stop after their episodes in progress, as on Ctrl-C (which reaches them too:
      // they inherited the handler, and a second signal would end them at once, so it is sent
      // once only).
      for (const pid_t pid : pids) kill(pid, SIGTERM);
      passed_on = true;
    }
    for (auto it = pids.begin(); it != pids.end();) {
      int status = 0;
      if (waitpid(*it, &status, WNOHANG) == *it) {
        ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
        it = pids.erase(it);
      } else {
        ++it;
      }
    }
    if (progress) progress(done.sum());
    if (!pids.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  return ok;
}

}  // namespace ecosim
