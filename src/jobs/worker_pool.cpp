#include "jobs/worker_pool.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <thread>

#include "util/errors.hpp"

namespace ecosim {

bool run_in_workers(int workers, const std::vector<int>& todo,
                    const std::function<void(const std::vector<int>&)>& work,
                    const std::function<void()>& poll) {
  std::vector<pid_t> pids;
  std::fflush(nullptr);
  for (int w = 0; w < workers; ++w) {
    std::vector<int> share;
    for (std::size_t j = static_cast<std::size_t>(w); j < todo.size();
         j += static_cast<std::size_t>(workers)) {
      share.push_back(todo[j]);
    }
    const pid_t pid = fork();
    if (pid < 0) throw Error("cannot start worker process");
    if (pid == 0) {
      int code = 0;
      try {
        work(share);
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
  while (!pids.empty()) {
    for (auto it = pids.begin(); it != pids.end();) {
      int status = 0;
      if (waitpid(*it, &status, WNOHANG) == *it) {
        ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
        it = pids.erase(it);
      } else {
        ++it;
      }
    }
    poll();
    if (!pids.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  return ok;
}

}  // namespace ecosim
