#include "mpi/mpi_ranks.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <deque>

#include "results/batch_transfer.hpp"
#include "results/results_sink.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

// A worker's request carries the episodes of its last batch (the bytes of an in-memory results
// database; empty in its first requests). Rank 0 answers each request with one batch: (group,
// episode) pairs as ints, none meaning "no more work".
constexpr int kTagRequest = 1;
constexpr int kTagBatch = 2;
// Requests a worker keeps outstanding, so that its next batch is already there when it finishes
// one (rank 0 answers between its own episodes).
constexpr int kOutstanding = 2;
constexpr std::size_t kMaxBatch = 512;
constexpr int kMaxSimulatingJob = 8;  // ranks

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw Error(std::string("MPI: ") + what + " failed");
}

std::vector<int> flatten(const EpisodeItems& items) {
  std::vector<int> v;
  for (const auto& [g, k] : items) {
    v.push_back(g);
    v.push_back(k);
  }
  return v;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr) return;  // not started by mpirun
  check(MPI_Init(&argc, &argv), "MPI_Init");
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (size_ > 1) set_distributed_ranks(this);
}

MpiSession::~MpiSession() {
  if (!active_) return;
  set_distributed_ranks(nullptr);
  MPI_Finalize();
}

void MpiSession::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

void MpiSession::serve(const EpisodeItems& items, const EpisodeWork& work, SqliteDb& out,
                       const std::vector<std::int64_t>& run_of_group,
                       const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
  // Guided batches: a quarter of the remaining episodes' share per rank, at most 512. Early
  // batches are big, so rank 0's cost per batch (a transaction, which dominates below a few
  // hundred episodes: bench/ingest_bench, docs/performance.md) is paid rarely; late ones shrink
  // to single episodes, so that no rank sits idle at the end while another still holds a big
  // batch (a dense cell costs many times an empty one).
  const auto batch_size = [&](std::size_t remaining) {
    return std::clamp<std::size_t>(remaining / (4 * static_cast<std::size_t>(size_)), 1, kMaxBatch);
  };
  // In a small job rank 0 runs episodes too between messages; in a large one it only serves, so
  // that no rank waits for it.
  const bool simulate = size_ <= kMaxSimulatingJob;
  // Batches are handed out from the front of the list, rank 0's own episodes taken from the back:
  // each side then runs long stretches of one cell (one plan) in a row.
  std::size_t next = 0, end = items.size();
  int done = 0;
  std::vector<int> pending(static_cast<std::size_t>(size_), kOutstanding);
  pending[0] = 0;
  int workers_left = size_ - 1;
  std::unique_ptr<Traffic> traffic;
  struct Send {
    std::vector<int> items;  // alive until the send completes
    MPI_Request request;
  };
  std::deque<Send> sends;  // deque: adding does not move the buffers of earlier sends
  const auto stopped = [&] { return stop != nullptr && stop->load(); };
  const auto take = [&](std::size_t n) {
    EpisodeItems b;
    while (!stopped() && next < end && b.size() < n) b.push_back(items[next++]);
    return b;
  };
  const auto answer = [&](const MPI_Status& st) {
    int bytes = 0;
    MPI_Get_count(&st, MPI_BYTE, &bytes);
    std::string buf(static_cast<std::size_t>(bytes), '\0');
    check(MPI_Recv(buf.data(), bytes, MPI_BYTE, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
    // Sent without waiting: a blocking send can wait until the rank, busy with its other batch,
    // next enters MPI, and rank 0 would sit idle all that time.
    sends.push_back({flatten(take(batch_size(end - next))), MPI_REQUEST_NULL});
    Send& b = sends.back();
    check(MPI_Isend(b.items.data(), static_cast<int>(b.items.size()), MPI_INT, st.MPI_SOURCE,
                    kTagBatch, MPI_COMM_WORLD, &b.request),
          "MPI_Isend");
    if (b.items.empty() && --pending[static_cast<std::size_t>(st.MPI_SOURCE)] == 0) {
      --workers_left;
    }
    // Forget the sends that have completed, oldest first.
    while (!sends.empty()) {
      int finished = 0;
      check(MPI_Test(&sends.front().request, &finished, MPI_STATUS_IGNORE), "MPI_Test");
      if (!finished) break;
      sends.pop_front();
    }
    if (bytes > 0) {
      done += static_cast<int>(ingest_batch(out, buf, run_of_group));
      if (progress) progress(done);
    }
  };
  while (workers_left > 0 || (next < end && !stopped())) {
    int flag = 0;
    MPI_Status st;
    check(MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
    if (flag) {
      answer(st);
      continue;
    }
    if (simulate && next < end && !stopped()) {
      // Rank 0 runs one episode itself, then looks at its messages again.
      if (!traffic) traffic = work.make_traffic();
      const EpisodeItems one{items[--end]};
      DatabaseSinks sinks(out, &run_of_group, nullptr);
      run_episode_items(work, *traffic, one, sinks, nullptr);
      done += 1;
      if (progress) progress(done);
      continue;
    }
    check(MPI_Probe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &st), "MPI_Probe");
    answer(st);
  }
  for (Send& b : sends) check(MPI_Wait(&b.request, MPI_STATUS_IGNORE), "MPI_Wait");
}

void MpiSession::work(const EpisodeWork& work) {
  const std::unique_ptr<Traffic> traffic = work.make_traffic();
  for (int i = 0; i < kOutstanding; ++i) {
    check(MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagRequest, MPI_COMM_WORLD), "MPI_Send");
  }
  int outstanding = kOutstanding;
  while (outstanding > 0) {
    MPI_Status st;
    check(MPI_Probe(0, kTagBatch, MPI_COMM_WORLD, &st), "MPI_Probe");
    int n = 0;
    MPI_Get_count(&st, MPI_INT, &n);
    std::vector<int> flat(static_cast<std::size_t>(n));
    check(MPI_Recv(flat.data(), n, MPI_INT, 0, kTagBatch, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Recv");
    --outstanding;
    if (n == 0) continue;
    EpisodeItems items;
    for (int i = 0; i + 1 < n; i += 2)
      items.emplace_back(flat[static_cast<std::size_t>(i)], flat[static_cast<std::size_t>(i) + 1]);
    SqliteDb batch = open_results_in_memory();
    DatabaseSinks sinks(batch, nullptr, nullptr);
    run_episode_items(work, *traffic, items, sinks, nullptr);
    const std::string bytes = batch.serialize();
    check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, kTagRequest,
                   MPI_COMM_WORLD),
          "MPI_Send");
    ++outstanding;
  }
}

}  // namespace ecosim
