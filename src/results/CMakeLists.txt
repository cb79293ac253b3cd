add_library(ecosim_results STATIC sqlite_db.cpp results_schema.cpp run_record.cpp cycle_results.cpp episode_results.cpp)
target_link_libraries(ecosim_results PUBLIC ecosim_experiment SQLite::SQLite3)
ecosim_warnings(ecosim_results)
