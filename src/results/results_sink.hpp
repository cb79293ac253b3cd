#pragma once
// The episode sink of `run` (and `eval`): each finished episode into the results database, in a
// transaction of its own.
#include <cstdint>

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

}  // namespace ecosim
