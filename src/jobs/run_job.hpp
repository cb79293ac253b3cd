#pragma once
// The job of `ecosim run`: one group, the plan's run; its episodes (those of this shard not yet
// stored) on the one job (jobs/job.hpp), each into the results database as it finishes.
#include <cstdint>
#include <utility>

#include "jobs/episode_work.hpp"
#include "jobs/job.hpp"
#include "plan/plan.hpp"
#include "traffic/traffic.hpp"

namespace ecosim {

// Starts SUMO on the plan's scenario and stops it again (about 0.1 s): a scenario SUMO cannot
// load, one that is not a 3-lane ring with the two vehicle types, or one too short for the
// largest n_c (check_ring_capacity), fails here with exit 2,
// before the command writes a run row (issue 12: bad scenarios left empty unfinished runs).
void check_scenario(const Plan& plan);

// How any process runs the plan's episodes (one group, 0); needs no database.
EpisodeWork run_episode_work(const Plan& plan, const TrafficFactory& make_traffic);

// The job of the plan's run, shard i/n: episodes k < episodes with k mod n == i not stored yet.
// `plan` must outlive the job.
Job make_run_job(const Plan& plan, std::pair<int, int> shard);

}  // namespace ecosim
