# The experiment configuration (its key table, reader and resolved-YAML writer), policies by
# name, and the random start of an episode.
add_library(ecosim_experiment STATIC experiment_config.cpp experiment_config_keys.cpp
                                     policy_factory.cpp episode_setup.cpp)
target_link_libraries(ecosim_experiment PUBLIC ecosim_config ecosim_policy ecosim_powertrain)
ecosim_warnings(ecosim_experiment)
ecosim_layer(ecosim_experiment experiment)
