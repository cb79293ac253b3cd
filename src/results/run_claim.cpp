#include "results/run_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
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
  // The file stays: removing it could let a third process lock a fresh file while a second
  // still holds the old one.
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
  // The pid is only for the message of a second process; the lock is what counts, so a failed
  // write is ignored.
  const std::string me = std::to_string(getpid());
  [[maybe_unused]] const bool noted =
      ftruncate(fd_, 0) == 0 && pwrite(fd_, me.data(), me.size(), 0) >= 0;
}

RunClaim::~RunClaim() {
  if (fd_ >= 0) close(fd_);  // releases the lock
}

}  // namespace ecosim
