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

// Rank 0's side of an MPI job: hands out batches of the items on request, stores the batches
// that come back, and (in a small job) runs episodes itself between messages.
class BatchServer {
 public:
  BatchServer(int size, const EpisodeItems& items, const EpisodeWork& work, SqliteDb& out,
              const std::vector<std::int64_t>& run_of_group,
              const std::function<void(int)>& progress, const std::atomic<bool>* stop)
      : size_(size),
        items_(items),
        work_(work),
        out_(out),
        run_of_group_(run_of_group),
        progress_(progress),
        stop_(stop),
        end_(items.size()),
        pending_(static_cast<std::size_t>(size), kOutstanding),
        workers_left_(size - 1) {
    pending_[0] = 0;
  }

  void serve() {
    // In a small job rank 0 runs episodes too between messages; in a large one it only serves,
    // so that no rank waits for it.
    const bool simulate = size_ <= kMaxSimulatingJob;
    while (workers_left_ > 0 || (next_ < end_ && !stopped())) {
      int flag = 0;
      MPI_Status st;
      check(MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
      if (flag) {
        answer(st);
        continue;
      }
      if (simulate && next_ < end_ && !stopped()) {
        run_own_episode();
        continue;
      }
      check(MPI_Probe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &st), "MPI_Probe");
      answer(st);
    }
    for (Send& b : sends_) check(MPI_Wait(&b.request, MPI_STATUS_IGNORE), "MPI_Wait");
  }

 private:
  struct Send {
    std::vector<int> items;  // alive until the send completes
    MPI_Request request;
  };

  bool stopped() const { return stop_ != nullptr && stop_->load(); }

  // Guided batches: a quarter of the remaining episodes' share per rank, at most 512. Early
  // batches are big, so rank 0's cost per batch (a transaction, which dominates below a few
  // hundred episodes: bench/ingest_bench, docs/performance.md) is paid rarely; late ones shrink
  // to single episodes, so that no rank sits idle at the end while another still holds a big
  // batch (a dense cell costs many times an empty one).
  std::size_t batch_size() const {
    return std::clamp<std::size_t>((end_ - next_) / (4 * static_cast<std::size_t>(size_)), 1,
                                   kMaxBatch);
  }

  // Batches are handed out from the front of the list, rank 0's own episodes taken from the
  // back: each side then runs long stretches of one cell (one plan) in a row.
  EpisodeItems take(std::size_t n) {
    EpisodeItems b;
    while (!stopped() && next_ < end_ && b.size() < n) b.push_back(items_[next_++]);
    return b;
  }

  void answer(const MPI_Status& st) {
    int bytes = 0;
    MPI_Get_count(&st, MPI_BYTE, &bytes);
    std::string buf(static_cast<std::size_t>(bytes), '\0');
    check(MPI_Recv(buf.data(), bytes, MPI_BYTE, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
    // Sent without waiting: a blocking send can wait until the rank, busy with its other batch,
    // next enters MPI, and rank 0 would sit idle all that time.
    sends_.push_back({flatten(take(batch_size())), MPI_REQUEST_NULL});
    Send& b = sends_.back();
    check(MPI_Isend(b.items.data(), static_cast<int>(b.items.size()), MPI_INT, st.MPI_SOURCE,
                    kTagBatch, MPI_COMM_WORLD, &b.request),
          "MPI_Isend");
    if (b.items.empty() && --pending_[static_cast<std::size_t>(st.MPI_SOURCE)] == 0) {
      --workers_left_;
    }
    forget_completed_sends();
    if (bytes > 0) {
      done_ += static_cast<int>(ingest_batch(out_, buf, run_of_group_));
      if (progress_) progress_(done_);
    }
  }

  // Forgets the sends that have completed, oldest first.
  void forget_completed_sends() {
    while (!sends_.empty()) {
      int finished = 0;
      check(MPI_Test(&sends_.front().request, &finished, MPI_STATUS_IGNORE), "MPI_Test");
      if (!finished) break;
      sends_.pop_front();
    }
  }

  // Rank 0 runs one episode itself, then looks at its messages again.
  void run_own_episode() {
    if (!traffic_) traffic_ = work_.make_traffic();
    const EpisodeItems one{items_[--end_]};
    DatabaseSinks sinks(out_, &run_of_group_, nullptr);
    run_episode_items(work_, *traffic_, one, sinks, nullptr);
    done_ += 1;
    if (progress_) progress_(done_);
  }

  int size_;
  const EpisodeItems& items_;
  const EpisodeWork& work_;
  SqliteDb& out_;
  const std::vector<std::int64_t>& run_of_group_;
  const std::function<void(int)>& progress_;
  const std::atomic<bool>* stop_;
  std::size_t next_ = 0, end_;
  int done_ = 0;
  std::vector<int> pending_;
  int workers_left_;
  std::unique_ptr<Traffic> traffic_;
  std::deque<Send> sends_;  // deque: adding does not move the buffers of earlier sends
};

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
  BatchServer(size_, items, work, out, run_of_group, progress, stop).serve();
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
