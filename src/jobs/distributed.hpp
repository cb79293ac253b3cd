#pragma once
// Episodes over the processes of an MPI job (`mpirun -np N ecosim eval|run ...`), behind an
// interface that needs no MPI header: the `ecosim` executable, when built with Open MPI and
// started by mpirun, installs an implementation (src/mpi); everything else sees none.
//
// Rank 0 owns the results database: it hands out batches of episodes on request, runs episodes
// itself between requests, and stores what the other ranks send back. The other ranks only run
// episodes: they build the same plans from the same input files.
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "jobs/episode_work.hpp"
#include "results/sqlite_db.hpp"

namespace ecosim {

class DistributedRanks {
 public:
  virtual ~DistributedRanks() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Rank 0: runs `items` over all ranks, storing them in `out` (group g into run_of_group[g]);
  // `progress(n)` is told how many are stored; no new batch is handed out once `*stop` is true.
  virtual void serve(const EpisodeItems& items, const EpisodeWork& work, SqliteDb& out,
                     const std::vector<std::int64_t>& run_of_group,
                     const std::function<void(int done)>& progress,
                     const std::atomic<bool>* stop) = 0;
  // Every other rank: runs what rank 0 hands out until it says the job is done.
  virtual void work(const EpisodeWork& work) = 0;
};

// The MPI job this process is part of, or nullptr (no MPI, or not started by mpirun, or 1 rank).
DistributedRanks* distributed_ranks();
void set_distributed_ranks(DistributedRanks* ranks);

}  // namespace ecosim
