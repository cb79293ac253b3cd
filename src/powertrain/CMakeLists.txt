# The BEV powertrain: lookup tables, parameters, the backward step, drive cycles. Knows nothing of
# files, SUMO, SQLite or YAML.
add_library(ecosim_powertrain STATIC lookup_table.cpp map_loading.cpp bev_powertrain.cpp motor_step_cache.cpp
                                     drive_cycle.cpp diagnostics.cpp cycle_simulation.cpp
                                     traction_limit.cpp)
target_link_libraries(ecosim_powertrain PUBLIC ecosim_util Eigen3::Eigen)
ecosim_warnings(ecosim_powertrain)
ecosim_layer(ecosim_powertrain powertrain)
