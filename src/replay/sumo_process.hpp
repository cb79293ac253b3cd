#pragma once
// sumo or sumo-gui as a child process for a TraCI client. libtraci's own Simulation::start joins
// the arguments with spaces into one shell command (a scenario path with a space broke replay) and,
// when the binary fails, retries the connection for a minute without a word of its output. Here
// the arguments go to the binary as they are (posix_spawn, no shell), its output is kept in a
// temporary file, and a child that exits before accepting the connection is reported at once
// with what it printed.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ecosim {

class SumoProcess {
 public:
  // Starts `argv` (argv[0] looked up in PATH) with "--remote-port P" appended, P a free port.
  explicit SumoProcess(std::vector<std::string> argv);
  ~SumoProcess();  // waits a little for the child to exit, then kills it
  SumoProcess(const SumoProcess&) = delete;
  SumoProcess& operator=(const SumoProcess&) = delete;

  // Connects libtraci to it; throws Error with the child's output if it exits first or does not
  // accept within `timeout_s`.
  void connect(double timeout_s = 60);
  // What the child printed so far (stdout and stderr).
  std::string output() const;

 private:
  bool exited(int& status);
  std::vector<std::string> argv_;
  std::filesystem::path log_;
  pid_t pid_ = -1;
  int port_ = 0;
  bool reaped_ = false;
};

}  // namespace ecosim
