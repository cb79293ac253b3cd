#pragma once
// One writer per run and shard. Two processes given the same command and database would both run
// the missing episodes, and the second died at its first insert with a raw UNIQUE-constraint
// error after doing its work. The claim is an exclusive lock (flock) on a small file beside the
// database, taken before any episode is chosen and released when the process ends, however it
// ends: a killed run leaves no stale claim. The file is removed when the claim ends normally (a
// killed process leaves it behind, unlocked, and the next claim takes it). Different shards of one
// run (several machines on one shared database) take different claims.
#include <cstdint>
#include <filesystem>
#include <string>

namespace ecosim {

class RunClaim {
 public:
  // `what` names the work in the message ("run 3", "campaign 1"). Throws InputError if another
  // process holds the claim, naming it, and Error if the lock file cannot be made (with errno).
  RunClaim(const std::filesystem::path& db, const std::string& what, std::pair<int, int> shard);
  ~RunClaim();
  RunClaim(const RunClaim&) = delete;
  RunClaim& operator=(const RunClaim&) = delete;

 private:
  int fd_ = -1;
  std::string name_;  // the lock file's path
};

}  // namespace ecosim
