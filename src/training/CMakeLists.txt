# Training: Algorithm 1 of the paper (the learning ego, learning curves, checkpoints, policy
# files), run as the one job of src/jobs; no SUMO here (the caller supplies the traffic).
add_library(ecosim_training STATIC training_config.cpp training_config_keys.cpp checkpoint.cpp
                                   learning_ego.cpp trainer.cpp)
target_link_libraries(ecosim_training PUBLIC ecosim_rl ecosim_jobs)
ecosim_warnings(ecosim_training)
ecosim_layer(ecosim_training training)
