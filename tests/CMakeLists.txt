find_package(GTest REQUIRED)
include(GoogleTest)

# One test file per source file, in folders that mirror src/.
add_executable(ecosim_tests
  support/temp_dir.cpp
  support/cli_runner.cpp
  support/db_dump.cpp
  support/scenario_builder.cpp
  support/unprivileged.cpp
  support/kill_run.cpp
  support/two_car_episode.cpp
  util/csv_table_test.cpp
  util/binary_io_test.cpp
  util/distinct_files_test.cpp
  util/file_kind_test.cpp
  powertrain/lookup_table_test.cpp
  powertrain/map_loading_test.cpp
  powertrain/bev_powertrain_test.cpp
  powertrain/bev_properties_test.cpp
  powertrain/drive_cycle_test.cpp
  powertrain/cycle_validation_test.cpp
  config/yaml_reader_test.cpp
  config/key_table_test.cpp
  config/config_keys_docs_test.cpp
  config/vehicle_file_test.cpp
  results/cycle_results_test.cpp
  results/sqlite_db_test.cpp
  results/campaign_records_test.cpp
  cli/cycle_command_test.cpp
  traffic/ring_check_test.cpp
  driving/neighbours_test.cpp
  driving/observation_test.cpp
  driving/actions_test.cpp
  driving/collisions_test.cpp
  driving/problem_scenarios_test.cpp
  driving/reward_test.cpp
  policy/policy_test.cpp
  experiment/episode_setup_test.cpp
  episode/episode_loop_test.cpp
  episode/problem_scenarios_episode_test.cpp
  episode/return_to_lane_episode_test.cpp
  experiment/experiment_config_test.cpp
  experiment/policy_factory_test.cpp
  plan/input_cache_test.cpp
  plan/command_inputs_test.cpp
  sumo/sumo_traffic_test.cpp
  sumo/scenario_files_test.cpp
  cli/run_command_test.cpp
  cli/command_options_test.cpp
  rl/jaakkola_learner_test.cpp
  rl/jaakkola_dense_test.cpp
  policy/fsm_controller_test.cpp
  policy/policy_file_test.cpp
  training/training_config_test.cpp
  training/trainer_test.cpp
  training/learning_ego_test.cpp
  training/checkpoint_test.cpp
  replay/replay_test.cpp
  replay/sumo_process_test.cpp
  eval/campaign_test.cpp
  eval/gates_test.cpp
  cli/eval_command_test.cpp
  cli/merge_command_test.cpp
  golden/golden_results_test.cpp
  fuzz/fuzz_regressions_test.cpp)
# PROJECT_SOURCE_DIR: the fuzz targets' feeds (fuzz/feed/*_feed.hpp), shared with the fuzz test.
target_include_directories(ecosim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
find_package(PNG REQUIRED)
target_link_libraries(ecosim_tests PRIVATE ecosim_cli GTest::gtest_main GTest::gmock PNG::PNG
                                           SQLite::SQLite3)  # sqlite_db_test opens a file with the C API
ecosim_warnings(ecosim_tests)
# Tests read the shipped data from the source tree.
gtest_discover_tests(ecosim_tests
  PROPERTIES ENVIRONMENT "ECOSIM_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SUMO_HOME=/usr/share/sumo"
  DISCOVERY_TIMEOUT 60)

# sumo-gui under a virtual X server: a replay screenshot must show the ego.
add_test(NAME replay_gui_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:ecosim_tests>
                 --gtest_filter=ReplayGui.*)
set_tests_properties(replay_gui_under_xvfb PROPERTIES
  ENVIRONMENT "ECOSIM_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SUMO_HOME=/usr/share/sumo" TIMEOUT 300)

# The committed SUMO network must be what its plain-XML sources generate.
add_test(NAME network_matches_sources COMMAND ${PROJECT_SOURCE_DIR}/tools/check-network.sh)
# The ring generator of the sensitivity study reproduces the shipped geometry.
add_test(NAME make_ring_matches_network COMMAND ${PROJECT_SOURCE_DIR}/tools/check-make-ring.sh)

# The quick campaign with the real binary and SUMO: eval --check and its JUnit file, the report
# (every figure with all its points, the five findings), and a partial campaign's report.
add_test(NAME quick_campaign_and_report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/eval/quick_campaign_report.sh
                 $<TARGET_FILE:ecosim> ${PROJECT_SOURCE_DIR})
set_tests_properties(quick_campaign_and_report PROPERTIES
  ENVIRONMENT "ECOSIM_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SUMO_HOME=/usr/share/sumo" TIMEOUT 600)

# A one-node Slurm on this machine (root only; skipped otherwise): a job array of shards of the
# quick campaign and its merge job give the tables of one process.
add_test(NAME slurm_array_and_merge
         COMMAND ${PROJECT_SOURCE_DIR}/tools/slurm/local-slurm-check.sh 4 2)
set_tests_properties(slurm_array_and_merge PROPERTIES
  ENVIRONMENT "ECOSIM=$<TARGET_FILE:ecosim>;ECOSIM_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SUMO_HOME=/usr/share/sumo"
  SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# mpirun -np 2 and 3 (real Open MPI, oversubscribed) give the tables of one process, for eval and
# run; a rank killed with SIGKILL stops the job naming it, and the rerun completes the campaign.
# Only where the executable was built with MPI (not the sanitizer preset).
if(TARGET ecosim_mpi)
  add_test(NAME mpi_equivalence_and_killed_rank
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_equivalence.sh
                   $<TARGET_FILE:ecosim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(mpi_equivalence_and_killed_rank PROPERTIES
    ENVIRONMENT "ECOSIM_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SUMO_HOME=/usr/share/sumo"
    TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# Reliability with the real binary (tests/reliability): bad inputs refused with exit code and
# message, the results database left as it was; kill -9 at random points and the rerun equal to an
# uninterrupted run (tools/kill-soak.sh runs the same with many kills).
add_test(NAME reliability_bad_inputs
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/reliability/bad_inputs.py
                 --ecosim $<TARGET_FILE:ecosim>)
set_tests_properties(reliability_bad_inputs PROPERTIES
  ENVIRONMENT "ECOSIM_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SUMO_HOME=/usr/share/sumo" TIMEOUT 400)
add_test(NAME reliability_kill_resume
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/reliability/kill_resume.py
                 --ecosim $<TARGET_FILE:ecosim> --kills 2)
set_tests_properties(reliability_kill_resume PROPERTIES
  ENVIRONMENT "ECOSIM_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SUMO_HOME=/usr/share/sumo"
  TIMEOUT 180 RUN_SERIAL TRUE)
