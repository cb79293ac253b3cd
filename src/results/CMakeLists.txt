# The results database: the only library that holds SQL. Schema, run rows, episodes and their
# traces, learning curves, summaries and the queries of `episodes` and `replay`.
add_library(ecosim_results STATIC sqlite_db.cpp run_claim.cpp insert_statement.cpp results_schema.cpp
                                  results_views.cpp sql_intervals.cpp cell_metric_table.cpp
                                  run_rows.cpp cycle_results.cpp episode_results.cpp
                                  training_blocks.cpp run_summary.cpp episode_listing.cpp
                                  stored_episode.cpp campaign_records.cpp merge_results.cpp row_copy.cpp
                                  batch_transfer.cpp fleet_results.cpp)
target_link_libraries(ecosim_results PUBLIC ecosim_episode PRIVATE SQLite::SQLite3)
ecosim_warnings(ecosim_results)
ecosim_layer(ecosim_results results)
