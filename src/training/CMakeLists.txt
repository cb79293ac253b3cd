# Training: Algorithm 1 of the paper on the co-simulation, with checkpoints and learning curves.
add_library(ecosim_training STATIC training_config.cpp training_config_keys.cpp checkpoint.cpp
                                   trainer.cpp)
target_link_libraries(ecosim_training PUBLIC ecosim_rl ecosim_results ecosim_sumo)
ecosim_warnings(ecosim_training)
