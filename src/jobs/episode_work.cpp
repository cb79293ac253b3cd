#include "jobs/episode_work.hpp"

namespace ecosim {

void run_episode_items(const EpisodeWork& work, Traffic& traffic, const EpisodeItems& items,
                       GroupSinks& sinks, const std::atomic<bool>* stop) {
  for (std::size_t j = 0; j < items.size();) {
    if (stop != nullptr && stop->load()) return;
    const int g = items[j].first;
    std::vector<int> episodes;
    for (; j < items.size() && items[j].first == g; ++j) episodes.push_back(items[j].second);
    work.run(traffic, g, episodes, sinks, stop);
  }
}

}  // namespace ecosim
