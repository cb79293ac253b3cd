#pragma once
// The episode sink of `run` (and `eval`): each finished episode into the results database, in a
// transaction of its own.
#include <cstdint>
#include <memory>
#include <vector>

#include "episode/episode_sink.hpp"
#include "plan/plan.hpp"
#include "results/episode_results.hpp"

namespace ecosim {

class ResultsSink final : public EpisodeSink {
 public:
  ResultsSink(SqliteDb& db, std::int64_t run_id, const Plan& plan)
      : db_(db), run_id_(run_id), plan_(plan) {}
  bool wants_steps() const override { return plan_.config.record_steps == RecordSteps::All; }
  void on_episode(const EpisodeResult& r) override {
    write_episode(db_, run_id_, plan_.config, r, wants_steps());
  }

 private:
  SqliteDb& db_;
  std::int64_t run_id_;
  const Plan& plan_;
};

// The sinks of a job that stores its groups in a results database: group g into run
// run_of_group[g], or into run g when `run_of_group` is null (a batch database of an MPI rank),
// each episode then told to `extra` if given (a progress count).
class DatabaseSinks final : public GroupSinks {
 public:
  DatabaseSinks(SqliteDb& db, const std::vector<std::int64_t>* run_of_group, EpisodeSink* extra)
      : db_(db), run_of_group_(run_of_group), extra_(extra) {}
  EpisodeSink& of_group(int group, const Plan& plan) override {
    const std::int64_t run_id =
        run_of_group_ != nullptr ? (*run_of_group_)[static_cast<std::size_t>(group)] : group;
    list_.reset();
    results_ = std::make_unique<ResultsSink>(db_, run_id, plan);
    std::vector<EpisodeSink*> sinks{results_.get()};
    if (extra_ != nullptr) sinks.push_back(extra_);
    list_ = std::make_unique<SinkList>(std::move(sinks));
    return *list_;
  }

 private:
  SqliteDb& db_;
  const std::vector<std::int64_t>* run_of_group_;
  EpisodeSink* extra_;
  std::unique_ptr<ResultsSink> results_;
  std::unique_ptr<SinkList> list_;
};

}  // namespace ecosim
