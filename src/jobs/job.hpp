#pragma once
// The one job of `run`, `eval` and `train`: a list of groups of episodes, each group one run of the
// results database with one plan (`run` and `train` have one group, `eval` one per campaign cell).
// Written once here: opening the database and the runs (and the campaign, if the groups are its
// cells), the claims that keep a second process off the same work, the list of episodes to do
// (this shard's, not stored yet), running them on worker processes or MPI ranks, and finishing
// the runs whose episodes are all done. The commands only describe their groups and how a process
// runs them (an EpisodeWork).
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "jobs/distributed.hpp"
#include "jobs/episode_job.hpp"
#include "jobs/episode_work.hpp"
#include "plan/run_record.hpp"
#include "results/campaign_records.hpp"
#include "results/run_claim.hpp"
#include "results/sqlite_db.hpp"

namespace ecosim {

struct JobRequest {
  std::filesystem::path out;    // the results database
  std::vector<RunRecord> runs;  // group g is run runs[g]
  int episodes = 0;             // per group: episodes 0 .. episodes - 1
  std::pair<int, int> shard{0, 1};
  // `eval`: the campaign whose cells the groups are; opened before the runs, and told which run
  // each cell is through `record_cell(db, campaign, group, run)`.
  std::optional<CampaignRow> campaign;
  std::function<void(SqliteDb& db, std::int64_t campaign_id, int group, std::int64_t run_id)>
      record_cell;
  // `train`: the episodes are not stored but counted (their effect is in the learner's
  // checkpoint); this many are done already, and a group is finished once all are counted.
  std::optional<int> counted_from;
};

// How a process runs the job's groups, on the simulators `make_traffic` starts.
using WorkFactory = std::function<EpisodeWork(const TrafficFactory& make_traffic)>;

class Job final : public EpisodeJob {
 public:
  // Opens (or creates) the database, the campaign and the runs, takes the claims, and lists the
  // episodes to do. Throws InputError if another process holds a claim. The request is not kept:
  // its run records (with the contents of every input file, for each of a campaign's cells) are
  // in the database once the constructor returns.
  Job(const JobRequest& request, WorkFactory make_work);

  const std::vector<std::int64_t>& run_ids() const { return run_of_group_; }
  std::int64_t campaign_id() const { return campaign_id_; }
  const EpisodeItems& todo() const { return items_; }
  bool resumed() const { return resumed_; }
  SqliteDb& db() { return db_; }

  bool execute(int workers, const TrafficFactory& make_traffic,
               const std::function<void(int done)>& progress,
               const std::atomic<bool>* stop) override;
  void execute_distributed(DistributedRanks& ranks, const TrafficFactory& make_traffic,
                           const std::function<void(int done)>& progress,
                           const std::atomic<bool>* stop) override;
  // Marks finished every run whose episodes are all done (and the campaign, if all its cells
  // are); returns the episodes done over all groups, each run once.
  std::int64_t finish();

 private:
  void run_share(const std::vector<int>& share, const TrafficFactory& make_traffic,
                 const std::function<void(int)>& progress, const std::atomic<bool>* stop) const;
  std::int64_t done_in(std::size_t group);

  std::filesystem::path out_;
  int episodes_;
  std::optional<int> counted_from_;
  bool campaign_;
  WorkFactory make_work_;
  SqliteDb db_;
  std::unique_ptr<RunClaim> claim_;  // the campaign's, or the single run's
  // One claim per further run with episodes to do: another job that shares a cell, or a `run` of
  // it, is refused before it works (issue 19 G).
  std::vector<std::unique_ptr<RunClaim>> run_claims_;
  std::int64_t campaign_id_ = 0;
  bool resumed_ = false;
  std::vector<std::int64_t> run_of_group_;
  EpisodeItems items_;  // (group, episode) to do, in group order
  int counted_ = 0;     // episodes run by this process's execute (counted jobs only)
};

}  // namespace ecosim
