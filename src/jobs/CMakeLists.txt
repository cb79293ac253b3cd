# Jobs: the episodes of a command on real simulators (SUMO), on one or more worker processes, with
# Ctrl-C handling; what `run` and `eval` execute.
add_library(ecosim_jobs STATIC worker_pool.cpp interrupt.cpp run_job.cpp distributed.cpp
                               episode_work.cpp)
target_link_libraries(ecosim_jobs PUBLIC ecosim_results ecosim_sumo)
ecosim_warnings(ecosim_jobs)
