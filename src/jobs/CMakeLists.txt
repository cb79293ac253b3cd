# Jobs: the one job of `run`, `eval` and `train` (job.hpp: runs, claims, the episodes to do, worker
# processes or MPI ranks, finishing), the SUMO traffic factory, Ctrl-C handling.
add_library(ecosim_jobs STATIC worker_pool.cpp interrupt.cpp job.cpp run_job.cpp distributed.cpp
                               episode_work.cpp)
target_link_libraries(ecosim_jobs PUBLIC ecosim_results ecosim_sumo)
ecosim_warnings(ecosim_jobs)
ecosim_layer(ecosim_jobs jobs)
