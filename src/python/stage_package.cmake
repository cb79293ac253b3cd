# Stages the Python package for its wheel (cmake -P, from the target ecosim_wheel): STAGE/ gets
# pyproject.toml and setup.py, STAGE/ecosim/ the modules of python/ecosim beside the compiled core
# (already there), _version.py and share/: the shipped ring, the policies its experiment file
# names and data/, in the source tree's layout so that the file's relative paths hold. What an
# earlier stage left (a removed module, setuptools' build/) is removed first.
#   cmake -DSOURCE=<source tree> -DSTAGE=<build>/python -DVERSION=<x.y.z> -P stage_package.cmake
foreach(var SOURCE STAGE VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "stage_package.cmake: -D${var}=... is required")
  endif()
endforeach()

file(GLOB stale_modules ${STAGE}/ecosim/*.py)
file(REMOVE_RECURSE ${stale_modules} ${STAGE}/ecosim/share ${STAGE}/ecosim/__pycache__
     ${STAGE}/build ${STAGE}/ecosim.egg-info)

file(COPY ${SOURCE}/python/pyproject.toml ${SOURCE}/python/setup.py DESTINATION ${STAGE})
file(GLOB modules ${SOURCE}/python/ecosim/*.py)
file(COPY ${modules} DESTINATION ${STAGE}/ecosim)
file(WRITE ${STAGE}/ecosim/_version.py
     "# Written by src/python/stage_package.cmake: the CMake project's version.\n__version__ = \"${VERSION}\"\n")

set(share ${STAGE}/ecosim/share)
set(ring ${SOURCE}/sumo_scenarios/highway3)
file(COPY ${ring}/scenario.sumocfg ${ring}/ring.net.xml ${ring}/vehicles.rou.xml ${ring}/experiment.yaml
     DESTINATION ${share}/sumo_scenarios/highway3)
set(policies ${SOURCE}/policies)
file(COPY ${policies}/av_with_e.policy ${policies}/av_without_e.policy ${policies}/level1.policy
          ${policies}/level2.policy DESTINATION ${share}/policies)
file(COPY ${SOURCE}/data DESTINATION ${share})
