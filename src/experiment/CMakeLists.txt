add_library(ecosim_experiment STATIC experiment_config.cpp experiment_config_keys.cpp
                                     policy_factory.cpp episode_setup.cpp episode_runner.cpp)
target_link_libraries(ecosim_experiment PUBLIC ecosim_config ecosim_policy ecosim_powertrain)
ecosim_warnings(ecosim_experiment)
