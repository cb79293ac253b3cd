# The plan: what a command resolves once (configuration and overrides, vehicle, policies, run
# record and identity). Reads the scenario's files, never runs SUMO: the simulator's version comes
# with the request (PlanRequest::sumo_version), so this layer does not link libsumo.
add_library(ecosim_plan STATIC run_record.cpp make_plan.cpp command_inputs.cpp input_cache.cpp)
target_link_libraries(ecosim_plan PUBLIC ecosim_experiment ecosim_scenario_files)
ecosim_warnings(ecosim_plan)
ecosim_layer(ecosim_plan plan)
