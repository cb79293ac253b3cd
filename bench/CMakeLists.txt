find_package(benchmark REQUIRED)

add_executable(powertrain_bench powertrain_step_bench.cpp)
target_link_libraries(powertrain_bench PRIVATE ecosim_config benchmark::benchmark_main)
target_compile_definitions(powertrain_bench PRIVATE ECOSIM_SOURCE_DATA_DIR="${ECOSIM_SOURCE_DATA_DIR}")
ecosim_warnings(powertrain_bench)

# Co-simulation step against bare libsumo; direct libsumo calls need SUMO's imported target here
# too (imported targets are local to the directory that finds them).
find_package(SUMO REQUIRED CONFIG HINTS /usr/share/sumo/cmake)
add_executable(cosim_step_bench cosim_step_bench.cpp state_reads.cpp recorded_calls.cpp)
target_link_libraries(cosim_step_bench PRIVATE ecosim_episode ecosim_sumo SUMO::libsumocpp CLI11::CLI11)
ecosim_warnings(cosim_step_bench)

# Learner update cost on recorded training traces, and training steps/s against co-simulation
# steps/s; both record or run episodes on SUMO through ecosim_training's configuration loader.
add_executable(learner_bench learner_bench.cpp)
target_link_libraries(learner_bench PRIVATE ecosim_training ecosim_sumo CLI11::CLI11)
ecosim_warnings(learner_bench)

add_executable(training_step_bench training_step_bench.cpp)
target_link_libraries(training_step_bench PRIVATE ecosim_training ecosim_sumo CLI11::CLI11)
ecosim_warnings(training_step_bench)

# Rank 0's ingest ceiling for MPI jobs: serialized episode batches committed per second.
add_executable(ingest_bench ingest_bench.cpp)
target_link_libraries(ingest_bench PRIVATE ecosim_results CLI11::CLI11)
ecosim_warnings(ingest_bench)

# ecosim's own work in a step, part by part (issue 31; docs/performance.md).
add_executable(step_parts_bench step_parts_bench.cpp)
target_link_libraries(step_parts_bench PRIVATE ecosim_driving ecosim_traffic ecosim_config benchmark::benchmark)
target_compile_definitions(step_parts_bench PRIVATE ECOSIM_SOURCE_DATA_DIR="${ECOSIM_SOURCE_DATA_DIR}")
ecosim_warnings(step_parts_bench)
