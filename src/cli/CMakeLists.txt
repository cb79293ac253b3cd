# The command line: one file per command (options, printing, exit codes), shared options, progress.
# Each command parses its options and calls the plan, jobs, training or results layers.
add_library(ecosim_cli STATIC cli_app.cpp command_options.cpp cycle_command.cpp run_command.cpp train_command.cpp
                              episodes_command.cpp replay_command.cpp eval_command.cpp report_command.cpp merge_command.cpp
                              progress.cpp job_progress.cpp)
target_link_libraries(ecosim_cli PUBLIC ecosim_training ecosim_jobs ecosim_eval ecosim_replay CLI11::CLI11)
ecosim_warnings(ecosim_cli)
ecosim_layer(ecosim_cli cli)

add_executable(ecosim main.cpp)
target_link_libraries(ecosim PRIVATE ecosim_cli)
if(TARGET ecosim_mpi)
  target_link_libraries(ecosim PRIVATE ecosim_mpi)
  target_compile_definitions(ecosim PRIVATE ECOSIM_HAVE_MPI=1)
endif()
ecosim_warnings(ecosim)
# The executable sits at the top of the build tree: build/<preset>/ecosim.
set_target_properties(ecosim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
