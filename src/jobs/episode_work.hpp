#pragma once
// How a process runs a job's episodes, the same for `run`'s and `eval`'s workers and for the
// ranks of an MPI job: a job is groups of episodes, each group with one plan (a campaign's cell;
// a run has one group, 0), numbered alike in every process.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "episode/episode_sink.hpp"
#include "traffic/traffic.hpp"

namespace ecosim {

struct EpisodeWork {
  std::function<std::unique_ptr<Traffic>()> make_traffic;
  // Runs `episodes` of group `group` on `traffic`, each finished one into
  // sinks.of_group(group, the group's plan); stops before the next episode once `*stop` is true.
  std::function<void(Traffic& traffic, int group, const std::vector<int>& episodes,
                     GroupSinks& sinks, const std::atomic<bool>* stop)>
      run;
};

// (group, episode) pairs.
using EpisodeItems = std::vector<std::pair<int, int>>;

// Runs `items` in their order, consecutive items of one group in one call of work.run.
void run_episode_items(const EpisodeWork& work, Traffic& traffic, const EpisodeItems& items,
                       GroupSinks& sinks, const std::atomic<bool>* stop);

// Counts finished episodes for a progress display: `progress(n)` after the n-th.
class ProgressSink final : public EpisodeSink {
 public:
  explicit ProgressSink(const std::function<void(int)>& progress) : progress_(progress) {}
  void on_episode(const EpisodeResult&) override {
    if (progress_) progress_(++done_);
  }

 private:
  const std::function<void(int)>& progress_;
  int done_ = 0;
};

}  // namespace ecosim
