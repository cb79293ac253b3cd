# The Python package `ecosim` (issue 22): its C++ core `_ecosim` (ecosim_module.cpp) built with
# pybind11 for Debian's /usr/bin/python3 when CMake finds pybind11 (apt: pybind11-dev,
# python3-dev), and the wheel of the package (python/ecosim, the core, the shipped files) in
# build/<preset>/dist/, installed with pip into a virtual environment (docs/python.md). The wheel
# packs what this build made: installing it costs seconds, not a second build of the C++.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "ecosim: pybind11 not found; no Python module (apt install pybind11-dev python3-dev)")
  return()
endif()
pybind11_add_module(ecosim_python MODULE ecosim_module.cpp)
set(ecosim_python_stage ${CMAKE_BINARY_DIR}/python)
set_target_properties(ecosim_python PROPERTIES OUTPUT_NAME _ecosim
                                               LIBRARY_OUTPUT_DIRECTORY ${ecosim_python_stage}/ecosim)
target_link_libraries(ecosim_python PRIVATE ecosim_sumo ecosim_plan ecosim_episode ecosim_results
                                            ecosim_training ecosim_eval ecosim_util)
ecosim_warnings(ecosim_python)

# The wheel: the package staged beside the core (stage_package.cmake), then built by pip with
# Debian's setuptools and wheel (python3-pip, python3-setuptools, python3-wheel): no index, no
# build isolation, no download. dist/ holds this build's wheel only.
execute_process(COMMAND /usr/bin/python3 -m pip --version
                RESULT_VARIABLE ecosim_has_pip ERROR_QUIET OUTPUT_QUIET)
execute_process(COMMAND /usr/bin/python3 -c "import setuptools, wheel"
                RESULT_VARIABLE ecosim_has_setuptools ERROR_QUIET OUTPUT_QUIET)
if(NOT ecosim_has_pip EQUAL 0 OR NOT ecosim_has_setuptools EQUAL 0)
  message(WARNING "ecosim: no Python wheel (and so no python_api test that passes): /usr/bin/python3 "
                  "lacks pip, setuptools or wheel (apt install python3-pip python3-setuptools "
                  "python3-wheel; tools/setup.sh installs them)")
  return()
endif()
set(ecosim_wheel_dir ${CMAKE_BINARY_DIR}/dist)
set(ecosim_wheel_stamp ${ecosim_wheel_dir}/.built)
file(GLOB ecosim_python_modules CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/ecosim/*.py)
file(GLOB_RECURSE ecosim_shipped_data CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/*)
set(ecosim_ring ${PROJECT_SOURCE_DIR}/sumo_scenarios/highway3)
add_custom_command(OUTPUT ${ecosim_wheel_stamp}
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DSTAGE=${ecosim_python_stage}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/stage_package.cmake
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ecosim_wheel_dir}
  COMMAND /usr/bin/python3 -m pip wheel --quiet --no-index --no-deps --no-build-isolation
          --disable-pip-version-check --wheel-dir ${ecosim_wheel_dir} ${ecosim_python_stage}
  COMMAND ${CMAKE_COMMAND} -E touch ${ecosim_wheel_stamp}
  DEPENDS ecosim_python ${CMAKE_CURRENT_SOURCE_DIR}/stage_package.cmake
          ${PROJECT_SOURCE_DIR}/python/pyproject.toml ${PROJECT_SOURCE_DIR}/python/setup.py
          ${ecosim_python_modules} ${ecosim_shipped_data}
          ${ecosim_ring}/scenario.sumocfg ${ecosim_ring}/ring.net.xml ${ecosim_ring}/vehicles.rou.xml ${ecosim_ring}/experiment.yaml
          ${PROJECT_SOURCE_DIR}/policies/av_with_e.policy ${PROJECT_SOURCE_DIR}/policies/av_without_e.policy
          ${PROJECT_SOURCE_DIR}/policies/level1.policy ${PROJECT_SOURCE_DIR}/policies/level2.policy
  COMMENT "ecosim: the Python wheel in ${ecosim_wheel_dir}"
  VERBATIM)
add_custom_target(ecosim_wheel ALL DEPENDS ${ecosim_wheel_stamp})
