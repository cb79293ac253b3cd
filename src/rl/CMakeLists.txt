# The Jaakkola learner, tabular over observation indices; no SQLite, no SUMO.
add_library(ecosim_rl STATIC jaakkola_learner.cpp)
target_link_libraries(ecosim_rl PUBLIC ecosim_policy)
ecosim_warnings(ecosim_rl)
ecosim_layer(ecosim_rl rl)
