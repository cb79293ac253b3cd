#include "jobs/run_job.hpp"

#include <memory>

#include "episode/episode_loop.hpp"
#include "experiment/episode_setup.hpp"
#include "sumo/sumo_traffic.hpp"

namespace ecosim {

EpisodeWork run_episode_work(const Plan& plan, const TrafficFactory& make_traffic) {
  auto ego = std::shared_ptr<Driver>(make_ego_driver(plan));
  EpisodeWork w;
  w.make_traffic = [&plan, make_traffic] { return make_traffic(traffic_request(plan)); };
  w.run = [&plan, ego](Traffic& traffic, int group, const std::vector<int>& episodes,
                       GroupSinks& sinks, const std::atomic<bool>* stop) {
    run_episodes(traffic, plan, *ego, episodes, sinks.of_group(group, plan), stop);
  };
  return w;
}

void check_scenario(const Plan& plan) {
  const std::unique_ptr<Traffic> t = make_sumo_traffic(traffic_request(plan));
  check_ring_capacity(plan.config, t->road(), t->vehicle_length_m());
}

Job make_run_job(const Plan& plan, std::pair<int, int> shard) {
  JobRequest r;
  r.out = plan.config.out;
  r.runs = {plan.run};
  r.episodes = plan.config.episodes;
  r.shard = shard;
  return Job(r, [&plan](const TrafficFactory& make_traffic) {
    return run_episode_work(plan, make_traffic);
  });
}

}  // namespace ecosim
