#include "jobs/episode_work.hpp"

#include "episode/episode_loop.hpp"
#include "results/results_sink.hpp"

namespace ecosim {

void run_episode_items(const EpisodeWork& work, Traffic& traffic, const EpisodeItems& items,
                       SqliteDb& db, const std::vector<std::int64_t>* run_of_group,
                       EpisodeSink* extra, const std::atomic<bool>* stop) {
  for (std::size_t j = 0; j < items.size();) {
    if (stop != nullptr && stop->load()) return;
    const int g = items[j].first;
    std::vector<int> episodes;
    for (; j < items.size() && items[j].first == g; ++j) episodes.push_back(items[j].second);
    const std::int64_t run_id =
        run_of_group != nullptr ? (*run_of_group)[static_cast<std::size_t>(g)] : g;
    work.run(traffic, g, episodes, db, run_id, extra, stop);
  }
}

void run_into_database(Traffic& traffic, const Plan& plan, Driver& ego,
                       const std::vector<int>& episodes, SqliteDb& db, std::int64_t run_id,
                       EpisodeSink* extra, const std::atomic<bool>* stop) {
  ResultsSink results(db, run_id, plan);
  std::vector<EpisodeSink*> sinks{&results};
  if (extra != nullptr) sinks.push_back(extra);
  SinkList all(sinks);
  run_episodes(traffic, plan, ego, episodes, all, stop);
}

}  // namespace ecosim
