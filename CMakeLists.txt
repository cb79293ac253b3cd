cmake_minimum_required(VERSION 3.25)
project(ecosim VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Co-simulation for energy-efficient autonomous driving (SUMO + BEV powertrain + level-k RL)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also go into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(ECOSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ECOSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(ECOSIM_WITH_MPI "mpirun -np N ecosim eval|run over Open MPI, if CMake finds MPI" ON)
# Off in the sanitizer presets: an instrumented module cannot load into an uninstrumented Python.
option(ECOSIM_BUILD_PYTHON "The Python module `ecosim` (src/python), if CMake finds pybind11" ON)
option(ECOSIM_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; the fuzz preset)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(EcosimWarnings)
include(EcosimLayers)
include(EcosimVersion)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED)
if(ECOSIM_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "ecosim: MPI not found; building without mpirun support (apt install libopenmpi-dev)")
  endif()
endif()

# Where the shipped vehicles and drive cycles live; the binary falls back to it when
# ECOSIM_DATA_DIR is not set in the environment.
set(ECOSIM_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
# Where the Python tools live (the report of `ecosim report`); ECOSIM_TOOLS_DIR overrides it.
set(ECOSIM_SOURCE_TOOLS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/tools")

add_subdirectory(src)

if(ECOSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ECOSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ECOSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
