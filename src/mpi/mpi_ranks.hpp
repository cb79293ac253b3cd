#pragma once
// Open MPI behind DistributedRanks (src/jobs/distributed.hpp). Only the `ecosim` executable links
// this library, and only when CMake found Open MPI.
#include <string>

#include "jobs/distributed.hpp"

namespace ecosim {

// MPI for the life of the process, if it was started by mpirun (Open MPI sets
// OMPI_COMM_WORLD_SIZE); with more than one rank it installs itself as distributed_ranks().
class MpiSession final : public DistributedRanks {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession() override;  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return active_; }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  // Stops every rank of the job (a command failed on this one) with this exit code.
  [[noreturn]] void abort(int code);

  void serve(const EpisodeItems& items, const EpisodeWork& work, SqliteDb& out,
             const std::vector<std::int64_t>& run_of_group,
             const std::function<void(int)>& progress, const std::atomic<bool>* stop) override;
  void work(const EpisodeWork& work) override;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace ecosim
