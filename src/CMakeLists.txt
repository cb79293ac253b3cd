# Libraries in dependency order:
#   util -> powertrain -> config
#   util -> traffic -> sumo;  traffic -> driving -> policy -> rl
#   config, sumo, policy -> experiment -> results -> cli
#   rl, results, sumo -> training -> cli
# The powertrain knows nothing of files, SUMO or SQLite; only src/sumo includes libsumo.
add_subdirectory(util)
add_subdirectory(powertrain)
add_subdirectory(config)
add_subdirectory(traffic)
add_subdirectory(sumo)
add_subdirectory(driving)
add_subdirectory(policy)
add_subdirectory(rl)
add_subdirectory(experiment)
add_subdirectory(results)
add_subdirectory(training)
add_subdirectory(replay)
add_subdirectory(cli)
