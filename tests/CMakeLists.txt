find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer of src/ (tests/<folder> holds the tests of src/<folder>), each
# linking only that layer's library and, through it, the layers below (src/CMakeLists.txt). Headers
# are found through the include roots of linked libraries only (cmake/EcosimLayers.cmake), so a
# test that includes an upper layer does not build; `layering_refuses_upward_include` below checks
# that it does not. Tests that drive the command line are the cli layer's.
set(ecosim_test_env "ECOSIM_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SUMO_HOME=/usr/share/sumo")

# Helpers every layer may use (temporary directories, scenarios, an unprivileged child).
add_library(ecosim_test_support STATIC support/temp_dir.cpp support/scenario_builder.cpp
                                       support/unprivileged.cpp)
target_include_directories(ecosim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ecosim_test_support PUBLIC ecosim_util GTest::gtest GTest::gmock)
ecosim_warnings(ecosim_test_support)

# ecosim_layer_tests(LAYER LINKS lib... SOURCES file...): the executable tests_LAYER.
function(ecosim_layer_tests layer)
  cmake_parse_arguments(T "" "" "LINKS;SOURCES" ${ARGN})
  add_executable(tests_${layer} ${T_SOURCES})
  target_link_libraries(tests_${layer} PRIVATE ${T_LINKS} ecosim_test_support GTest::gtest_main)
  ecosim_warnings(tests_${layer})
  # Tests read the shipped data from the source tree.
  gtest_discover_tests(tests_${layer} PROPERTIES ENVIRONMENT "${ecosim_test_env}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

ecosim_layer_tests(util LINKS ecosim_util SOURCES
  util/csv_table_test.cpp util/binary_io_test.cpp util/distinct_files_test.cpp
  util/file_kind_test.cpp)
ecosim_layer_tests(powertrain LINKS ecosim_powertrain SOURCES
  powertrain/lookup_table_test.cpp powertrain/map_loading_test.cpp
  powertrain/bev_powertrain_test.cpp powertrain/drive_cycle_test.cpp powertrain/traction_limit_test.cpp
  powertrain/motor_step_cache_test.cpp)
ecosim_layer_tests(config LINKS ecosim_config SOURCES
  config/yaml_reader_test.cpp config/key_table_test.cpp config/vehicle_file_test.cpp
  config/bev_properties_test.cpp config/cycle_validation_test.cpp config/energy_balance_test.cpp)
ecosim_layer_tests(traffic LINKS ecosim_traffic SOURCES traffic/ring_check_test.cpp)
ecosim_layer_tests(driving LINKS ecosim_driving SOURCES
  driving/neighbours_test.cpp driving/observation_test.cpp driving/actions_test.cpp
  driving/collisions_test.cpp driving/problem_scenarios_test.cpp driving/reward_test.cpp)
# SumoTraffic's collisions are checked against the geometric rule of src/driving, below it.
ecosim_layer_tests(sumo LINKS ecosim_sumo ecosim_scenario_files ecosim_driving SOURCES
  sumo/sumo_traffic_test.cpp sumo/scenario_files_test.cpp)
ecosim_layer_tests(policy LINKS ecosim_policy SOURCES
  policy/policy_test.cpp policy/fsm_controller_test.cpp policy/policy_file_test.cpp)
ecosim_layer_tests(rl LINKS ecosim_rl SOURCES
  rl/jaakkola_learner_test.cpp rl/jaakkola_dense_test.cpp)
ecosim_layer_tests(experiment LINKS ecosim_experiment SOURCES
  experiment/episode_setup_test.cpp experiment/experiment_config_test.cpp
  experiment/policy_factory_test.cpp)
ecosim_layer_tests(plan LINKS ecosim_plan SOURCES
  plan/input_cache_test.cpp plan/command_inputs_test.cpp)
ecosim_layer_tests(episode LINKS ecosim_episode SOURCES
  support/two_car_episode.cpp
  episode/episode_loop_test.cpp episode/problem_scenarios_episode_test.cpp
  episode/return_to_lane_episode_test.cpp episode/ego_env_test.cpp episode/fleet_energy_test.cpp
  episode/collision_anatomy_test.cpp)

# The tables of a results database as text (results and every layer above).
add_library(ecosim_test_db STATIC support/db_dump.cpp)
target_link_libraries(ecosim_test_db PUBLIC ecosim_results ecosim_test_support)
ecosim_warnings(ecosim_test_db)

# sqlite_db_test opens a file with SQLite's C API, as another program would.
ecosim_layer_tests(results LINKS ecosim_results ecosim_test_db SQLite::SQLite3 SOURCES
  results/cycle_results_test.cpp results/sqlite_db_test.cpp results/campaign_records_test.cpp
  results/fleet_results_test.cpp results/run_claim_test.cpp results/cell_metric_table_test.cpp)
ecosim_layer_tests(jobs LINKS ecosim_jobs ecosim_traffic SOURCES jobs/job_test.cpp)
ecosim_layer_tests(training LINKS ecosim_training ecosim_test_db SOURCES
  support/level1_training.cpp
  training/training_config_test.cpp training/trainer_test.cpp training/learning_ego_test.cpp
  training/checkpoint_test.cpp)
# The docs test reads the key tables of experiment, training and campaign files: eval's layer.
ecosim_layer_tests(eval LINKS ecosim_eval ecosim_training SOURCES
  eval/campaign_test.cpp eval/gates_test.cpp eval/cell_plans_test.cpp
  eval/config_keys_docs_test.cpp)
ecosim_layer_tests(replay LINKS ecosim_replay SOURCES replay/sumo_process_test.cpp)

# The command line, in-process (support/cli_runner), and what runs it: the golden results and the
# fuzz regressions (PROJECT_SOURCE_DIR: the fuzz targets' feeds, fuzz/feed/*_feed.hpp).
find_package(PNG REQUIRED)
ecosim_layer_tests(cli LINKS ecosim_cli ecosim_test_db PNG::PNG SOURCES
  support/cli_runner.cpp support/kill_run.cpp support/level1_training.cpp
  cli/cycle_command_test.cpp cli/run_command_test.cpp cli/command_options_test.cpp
  cli/train_command_test.cpp cli/replay_command_test.cpp cli/eval_command_test.cpp
  cli/merge_command_test.cpp
  golden/golden_results_test.cpp fuzz/fuzz_regressions_test.cpp)
target_include_directories(tests_cli PRIVATE ${PROJECT_SOURCE_DIR})

# The layering itself: a test of the util layer that includes jobs/job.hpp must not compile.
add_executable(layering_probe EXCLUDE_FROM_ALL util/layering_probe.cpp)
target_link_libraries(layering_probe PRIVATE ecosim_util)
add_test(NAME layering_refuses_upward_include
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_probe)
set_tests_properties(layering_refuses_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "jobs/job.hpp: No such file or directory")

# sumo-gui under a virtual X server: a replay screenshot must show the ego.
add_test(NAME replay_gui_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:tests_cli>
                 --gtest_filter=ReplayGui.*)
set_tests_properties(replay_gui_under_xvfb PROPERTIES ENVIRONMENT "${ecosim_test_env}" TIMEOUT 300)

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

# The study tools against the binary (issue 21): sanity-eval.sh on its campaign prints the
# cell_metrics intervals, the run_rewards view equals the ratio estimator, results_views.py finds
# a training run by its file.
add_test(NAME tools_against_the_binary
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/tools_check.py
                 --ecosim $<TARGET_FILE:ecosim>)
set_tests_properties(tools_against_the_binary PROPERTIES ENVIRONMENT "${ecosim_test_env}"
                     TIMEOUT 120)

# The Python API against the binary (issue 22): the shipped AV w/ e policy driving ecosim.Env gives
# `ecosim run`'s rows bit for bit; resets, errors, one Env per process. Where the module is built,
# against the package as pip installs it: the build's wheel in a virtual environment
# (tests/python/run_installed.sh); without ECOSIM_DATA_DIR, so the package finds its own data.
if(TARGET ecosim_python)
  add_test(NAME python_api
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run_installed.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(python_api PROPERTIES
    ENVIRONMENT "SUMO_HOME=/usr/share/sumo;ECOSIM=$<TARGET_FILE:ecosim>"
    TIMEOUT 300)
endif()
