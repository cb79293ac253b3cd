#include "episode/episode_sink.hpp"

namespace ecosim {

bool SinkList::wants_steps() const {
  for (const EpisodeSink* s : sinks_) {
    if (s->wants_steps()) return true;
  }
  return false;
}

void SinkList::on_ego_decision(const EgoDecision& d) {
  for (EpisodeSink* s : sinks_) s->on_ego_decision(d);
}

void SinkList::on_episode(const EpisodeResult& result) {
  for (EpisodeSink* s : sinks_) s->on_episode(result);
}

}  // namespace ecosim
