# Training: Algorithm 1 of the paper (the learning ego, learning curves, checkpoints, policy
# files) on the episode loop; no SUMO here (the caller supplies the traffic).
add_library(ecosim_training STATIC training_config.cpp training_config_keys.cpp checkpoint.cpp
                                   learning_ego.cpp trainer.cpp)
target_link_libraries(ecosim_training PUBLIC ecosim_rl ecosim_results)
ecosim_warnings(ecosim_training)
