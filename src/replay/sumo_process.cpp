#include "replay/sumo_process.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <libsumo/libtraci.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "util/errors.hpp"

extern char** environ;

namespace ecosim {
namespace {

// A port no one listens on now: the kernel's choice for a socket bound to port 0.
int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  if (s < 0) throw Error(std::string("replay: cannot open a socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const int e = errno;
    close(s);
    throw Error(std::string("replay: cannot find a free port: ") + std::strerror(e));
  }
  close(s);
  return ntohs(a.sin_port);
}

std::string status_text(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "stopped";
}

}  // namespace

SumoProcess::SumoProcess(std::vector<std::string> argv) : argv_(std::move(argv)) {
  port_ = free_port();
  argv_.push_back("--remote-port");
  argv_.push_back(std::to_string(port_));
  char log_name[] = "/tmp/ecosim-sumo-XXXXXX";
  const int fd = mkstemp(log_name);
  if (fd < 0) {
    throw Error(std::string("replay: cannot create a temporary file for SUMO's output: ") +
                std::strerror(errno));
  }
  log_ = log_name;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fd, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fd);
  std::vector<char*> args;
  for (std::string& a : argv_) args.push_back(a.data());
  args.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fd);
  if (rc != 0) {
    std::filesystem::remove(log_);
    throw Error("replay: cannot start " + argv_[0] + ": " + std::strerror(rc));
  }
}

SumoProcess::~SumoProcess() {
  int status = 0;
  for (int i = 0; i < 50 && !exited(status); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!exited(status)) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
  }
  std::error_code ec;
  std::filesystem::remove(log_, ec);
}

bool SumoProcess::exited(int& status) {
  if (reaped_) return true;
  if (waitpid(pid_, &status, WNOHANG) == pid_) reaped_ = true;
  return reaped_;
}

std::string SumoProcess::output() const {
  std::ifstream in(log_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void SumoProcess::connect(double timeout_s) {
  // A write to a socket SUMO has closed must be an error here, not a silent exit on SIGPIPE.
  signal(SIGPIPE, SIG_IGN);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int status = 0;
    if (exited(status)) {
      throw Error("replay: " + argv_[0] + " " + status_text(status) +
                  " before accepting a connection; it printed:\n" + output());
    }
    try {
      libtraci::Simulation::init(port_, 0, "localhost");
      return;
    } catch (const std::exception&) {
      // Not listening yet: the binary is still loading the scenario.
    }
    if (std::chrono::steady_clock::now() > deadline) {
      throw Error("replay: " + argv_[0] + " did not accept a connection within " +
                  std::to_string(static_cast<int>(timeout_s)) + " s; it printed:\n" + output());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace ecosim
