# Libraries in dependency order: util -> powertrain -> config -> results -> cli.
# The powertrain knows nothing of files or SQLite; config turns files into model structs.
add_subdirectory(util)
add_subdirectory(powertrain)
add_subdirectory(config)
add_subdirectory(results)
add_subdirectory(cli)
