#include "support/kill_run.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "support/cli_runner.hpp"
#include "support/db_dump.hpp"

namespace ecosim::test {

bool wait_for_rows(const std::filesystem::path& db, const std::string& table, long long min_rows) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    // The table must exist before it is counted (count_rows on a missing table fails).
    if (std::filesystem::exists(db.string() + "-wal") &&
        count_rows(db, "SELECT count(*) FROM sqlite_master WHERE name = '" + table + "'") == 1 &&
        count_rows(db, "SELECT count(*) FROM " + table) >= min_rows) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

bool kill_once_episodes_stored(const std::vector<std::string>& args,
                               const std::filesystem::path& db, long long min_episodes) {
  return WIFSIGNALED(signal_once_rows_stored(args, db, "episodes", min_episodes, SIGKILL));
}

int signal_once_rows_stored(const std::vector<std::string>& args, const std::filesystem::path& db,
                            const std::string& table, long long min_rows, int sig) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) _exit(run_ecosim_plain(args));
  wait_for_rows(db, table, min_rows);
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

}  // namespace ecosim::test
