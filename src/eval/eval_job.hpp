#pragma once
// The job of `ecosim eval`: every cell of a campaign as a run of the results database, and the
// episodes of all cells (those of this shard not yet stored) on one or more worker processes.
// Items are handed to workers round-robin over the whole campaign, so that a dense cell does not
// leave a worker idle, and each worker keeps one simulator for the whole campaign.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "eval/campaign.hpp"
#include "jobs/distributed.hpp"
#include "jobs/episode_job.hpp"
#include "jobs/episode_work.hpp"
#include "jobs/job.hpp"
#include "plan/plan.hpp"
#include "results/campaign_records.hpp"

namespace ecosim {

struct EvalOptions {
  std::optional<int> episodes_per_cell;
  std::optional<std::filesystem::path> out;
  std::optional<RecordSteps> record;
  std::pair<int, int> shard{0, 1};
  std::string command_line;
  std::optional<std::string> sumo_version;  // for the run rows (SumoTraffic::version())
};

// What the campaign and the options decide together.
struct EvalSettings {
  std::filesystem::path out;  // the results database
  RecordSteps record;
  int episodes;  // per cell
  std::string command_line;
  std::optional<std::string> sumo_version;
};
// Throws InputError if neither names a results database.
EvalSettings eval_settings(const Campaign& c, const EvalOptions& o);

// A cell as overrides of the campaign's base experiment: the cell's policy, environment and
// density, the density's seed (cell_seed), and the campaign's episodes, steps, SOC range and
// record keys. The cell's identity is then its resolved configuration, as for any run.
ConfigOverrides cell_overrides(const Campaign& c, const CampaignCell& cell, const EvalSettings& s);

// The plan of one cell: the base experiment with the cell's overrides; one random stream per
// vehicle. Files are read through `inputs` if given.
Plan make_cell_plan(const Campaign& c, const CampaignCell& cell, const EvalSettings& s,
                    InputCache* inputs = nullptr);

// How any process runs the campaign's episodes: groups are the campaign's cells, in its order.
// Needs no database (the other ranks of an MPI job use it too). Its plans read their files
// through `inputs` (a cache of its own if none).
EpisodeWork eval_episode_work(const Campaign& c, const EvalSettings& s,
                              const TrafficFactory& make_traffic,
                              std::shared_ptr<InputCache> inputs = nullptr);

// The campaign as one job (jobs/job.hpp): a group per cell, each cell a run.
class EvalJob final : public EpisodeJob {
 public:
  // Plans every cell (so that any bad input fails before an episode runs), opens the database,
  // and finds or inserts the campaign, its cells' runs and their rows.
  EvalJob(const Campaign& campaign, const EvalOptions& options);

  std::int64_t campaign_id() const { return job_.campaign_id(); }
  const std::filesystem::path& out() const { return settings_.out; }
  int episodes_per_cell() const { return settings_.episodes; }
  std::size_t cells() const { return job_.run_ids().size(); }
  std::size_t todo() const { return job_.todo().size(); }
  bool resumed() const { return job_.resumed(); }

  bool execute(int workers, const TrafficFactory& make_traffic,
               const std::function<void(int done)>& progress,
               const std::atomic<bool>* stop) override {
    return job_.execute(workers, make_traffic, progress, stop);
  }
  void execute_distributed(DistributedRanks& ranks, const TrafficFactory& make_traffic,
                           const std::function<void(int done)>& progress,
                           const std::atomic<bool>* stop) override {
    job_.execute_distributed(ranks, make_traffic, progress, stop);
  }
  // Marks finished cells and the campaign; returns the episodes stored in all cells.
  std::int64_t finish() { return job_.finish(); }
  std::vector<CellMetrics> metrics() { return read_cell_metrics(job_.db(), campaign_id()); }

 private:
  const Campaign& campaign_;
  EvalSettings settings_;
  // The files every cell's plan reads, loaded once (worker processes inherit them).
  std::shared_ptr<InputCache> inputs_ = std::make_shared<InputCache>();
  Job job_;
};

}  // namespace ecosim
