#include "support/unprivileged.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

namespace ecosim::test {

int run_unprivileged(const std::function<int()>& body) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(100);
    int code = 101;
    try {
      code = body();
    } catch (...) {
      code = 102;
    }
    std::fflush(nullptr);
    _exit(code);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace ecosim::test
