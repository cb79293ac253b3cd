# Evaluation campaigns (`ecosim eval`): the campaign file, the cells as runs, their episodes on
# worker processes, and the policy gates.
add_library(ecosim_eval STATIC campaign.cpp campaign_keys.cpp campaign_sections.cpp eval_job.cpp gates.cpp)
target_link_libraries(ecosim_eval PUBLIC ecosim_jobs)
ecosim_warnings(ecosim_eval)
ecosim_layer(ecosim_eval eval)
