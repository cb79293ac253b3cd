#include "results/run_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "util/errors.hpp"

namespace ecosim {

RunClaim::RunClaim(const std::filesystem::path& db, const std::string& what,
                   std::pair<int, int> shard) {
  std::string name = db.string() + ".lock-";
  for (const char c : what) name += c == ' ' ? '-' : c;
  if (shard.second > 1) {
    name += "-shard" + std::to_string(shard.first) + "of" + std::to_string(shard.second);
  }
  // The file is removed when the claim ends (issue 33: a campaign left one per run behind). A
  // process that opened the old file just before it went could then lock a file no path names
  // while a third locks a fresh one: so a lock counts only while the path still names the file
  // locked, and a process that finds otherwise opens the path again.
  for (int attempt = 0;; ++attempt) {
    fd_ = open(name.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw Error(name + ": cannot create the lock file of " + what + ": " + std::strerror(errno));
    }
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      char pid[32] = {};
      const ssize_t n = pread(fd_, pid, sizeof pid - 1, 0);
      close(fd_);
      fd_ = -1;
      if (e == EWOULDBLOCK) {
        throw InputError(db.string() + ": " + what +
                         (shard.second > 1 ? " (shard " + std::to_string(shard.first) + "/" +
                                                 std::to_string(shard.second) + ")"
                                           : "") +
                         " is being written by another ecosim process" +
                         (n > 0 ? " (pid " + std::string(pid) + ")" : "") +
                         "; nothing was done: wait for it to finish");
      }
      throw Error(name + ": cannot lock: " + std::strerror(e));
    }
    struct stat held {
    }, named{};
    if (fstat(fd_, &held) == 0 && stat(name.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino) {
      break;
    }
    close(fd_);  // the file was removed (and maybe made anew) after it was opened
    fd_ = -1;
    if (attempt == 100) throw Error(name + ": cannot lock: the lock file keeps changing");
  }
  name_ = name;
  // The pid is only for the message of a second process; the lock is what counts, so a failed
  // write is ignored.
  const std::string me = std::to_string(getpid());
  [[maybe_unused]] const bool noted =
      ftruncate(fd_, 0) == 0 && pwrite(fd_, me.data(), me.size(), 0) >= 0;
}

RunClaim::~RunClaim() {
  if (fd_ < 0) return;
  unlink(name_.c_str());  // while the lock is held: see the constructor
  close(fd_);             // releases the lock
}

}  // namespace ecosim
