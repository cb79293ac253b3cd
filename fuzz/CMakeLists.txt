# libFuzzer targets, one per input reader (docs/fuzzing.md). Only in the fuzz preset: clang, with
# -fsanitize=fuzzer-no-link,address,undefined on every library (CMAKE_CXX_FLAGS) and libFuzzer's
# main linked into the targets here. What each target feeds its reader is in feed/*_feed.hpp,
# shared with the regression test of the normal suite (tests/fuzz/fuzz_regressions_test.cpp).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ECOSIM_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

# target name -> the library holding its reader
set(ecosim_fuzz_readers
  experiment_config ecosim_experiment
  training_config   ecosim_training
  campaign          ecosim_eval
  vehicle_file      ecosim_config
  csv_map           ecosim_powertrain
  drive_cycle       ecosim_powertrain
  policy_file       ecosim_policy
  checkpoint        ecosim_training)

add_custom_target(ecosim_fuzz_targets)
while(ecosim_fuzz_readers)
  list(POP_FRONT ecosim_fuzz_readers name library)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  ecosim_warnings(fuzz_${name})
  add_dependencies(ecosim_fuzz_targets fuzz_${name})
endwhile()

# Writes the small policy file and checkpoint seeds of corpus/ with the project's own writers:
#   build/fuzz/fuzz/make_binary_seeds fuzz/corpus
add_executable(make_binary_seeds make_binary_seeds.cpp)
target_include_directories(make_binary_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(make_binary_seeds PRIVATE ecosim_training)
ecosim_warnings(make_binary_seeds)
add_dependencies(ecosim_fuzz_targets make_binary_seeds)
