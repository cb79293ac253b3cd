# The Python package `ecosim` (issue 22): its C++ core `_ecosim` (ecosim_module.cpp) built with
# pybind11 for Debian's /usr/bin/python3 when CMake finds pybind11 (apt: pybind11-dev,
# python3-dev); the package is build/<preset>/python/ecosim/ (python/ecosim/__init__.py and the
# module), imported with PYTHONPATH=build/<preset>/python.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "ecosim: pybind11 not found; no Python module (apt install pybind11-dev python3-dev)")
  return()
endif()
pybind11_add_module(ecosim_python MODULE ecosim_module.cpp)
set(ecosim_python_dir ${CMAKE_BINARY_DIR}/python/ecosim)
set_target_properties(ecosim_python PROPERTIES OUTPUT_NAME _ecosim
                                               LIBRARY_OUTPUT_DIRECTORY ${ecosim_python_dir})
target_link_libraries(ecosim_python PRIVATE ecosim_sumo ecosim_plan ecosim_episode ecosim_results
                                            ecosim_training ecosim_eval)
ecosim_warnings(ecosim_python)
# The package's Python part, copied beside the module at every build.
add_custom_command(TARGET ecosim_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/python/ecosim/__init__.py
          ${ecosim_python_dir}/__init__.py)
# Where the source tree is (ecosim.SCENARIO, the shipped ring; gymnasium's registration).
file(GENERATE OUTPUT ${ecosim_python_dir}/_build.py
     CONTENT "# Written by src/python/CMakeLists.txt.\nSOURCE_DIR = r\"${PROJECT_SOURCE_DIR}\"\n")
