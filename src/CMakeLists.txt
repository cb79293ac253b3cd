# One static library per folder, added bottom-up; each depends only on libraries above it in
# this list (docs/architecture.md has the table). Each sees only the headers of the libraries it
# links (cmake/EcosimLayers.cmake): an include that runs up the list does not compile.
#   util        errors, CSV, files, RNG, binary I/O, version
#   powertrain  the BEV model (no files, SUMO, SQLite or YAML)
#   config      schema-checked YAML, the vehicle file
#   traffic     the Traffic interface, ring geometry, FakeTraffic
#   driving     neighbours, observations, actions, collisions, reward
#   sumo        SumoTraffic over libsumo (the only libsumo user); the scenario's files without SUMO
#   policy      policies, policy files, drivers (Policy / FSM) behind one interface
#   rl          the Jaakkola learner
#   experiment  the experiment configuration, policies by name, episode setup
#   plan        what a command resolves once: the Plan and make_plan
#   episode     the one episode loop and its sink interface
#   results     SQLite: the only library with SQL
#   jobs        the one job of run, eval and train: runs, claims, episodes over worker processes
#               or MPI ranks, Ctrl-C
#   training    the learning ego, Algorithm 1 as a job, checkpoints (the caller gives the traffic)
#   mpi         Open MPI ranks behind jobs/distributed.hpp (optional; only the executable links it)
#   eval        campaigns of cells (policy x traffic x n_c) as runs, policy gates
#   replay      stored episodes in sumo-gui through libtraci
#   cli         option parsing and printing, one file per command
#   python      the Python package's C++ core (pybind11; optional): the ego's environment
add_subdirectory(util)
add_subdirectory(powertrain)
add_subdirectory(config)
add_subdirectory(traffic)
add_subdirectory(driving)
add_subdirectory(sumo)
add_subdirectory(policy)
add_subdirectory(rl)
add_subdirectory(experiment)
add_subdirectory(plan)
add_subdirectory(episode)
add_subdirectory(results)
add_subdirectory(jobs)
add_subdirectory(training)
add_subdirectory(eval)
if(MPI_CXX_FOUND)
  add_subdirectory(mpi)
endif()
add_subdirectory(replay)
add_subdirectory(cli)
if(ECOSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
