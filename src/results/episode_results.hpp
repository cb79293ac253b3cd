#pragma once
// Writing co-simulation runs: a run row that a rerun of the same configuration finds again, and
// each episode (summary, step traces, collisions) in a transaction of its own, so that an
// interrupted run leaves whole episodes only and a rerun adds just the missing ones.
#include <cstdint>
#include <set>

#include "episode/episode_result.hpp"
#include "experiment/experiment_config.hpp"
#include "plan/run_record.hpp"
#include "results/sqlite_db.hpp"

namespace ecosim {

struct RunHandle {
  std::int64_t run_id = 0;
  bool resumed = false;         // the run existed already
  std::set<int> episodes_done;  // episodes already stored
};

// Finds the run of this kind with this run_key, or inserts it (with its files); one transaction.
RunHandle open_run(SqliteDb& db, const RunRecord& run);
void write_episode(SqliteDb& db, std::int64_t run_id, const ExperimentConfig& config,
                   const EpisodeResult& e, bool steps_recorded);
std::int64_t stored_episodes(SqliteDb& db, std::int64_t run_id);
void finish_run(SqliteDb& db, std::int64_t run_id, const std::string& finished_at);
// finished_at = NULL: a resumed run has work left.
void mark_run_unfinished(SqliteDb& db, std::int64_t run_id);

}  // namespace ecosim
