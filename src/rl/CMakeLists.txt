# The Jaakkola learner and training; no SQLite, no SUMO (training drives a Traffic).
add_library(ecosim_rl STATIC jaakkola_learner.cpp)
target_link_libraries(ecosim_rl PUBLIC ecosim_policy)
ecosim_warnings(ecosim_rl)
