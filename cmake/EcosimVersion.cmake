# The git revision is taken at configure time and again at every build (the version target below
# regenerates version.cpp), so a results row names the code that produced it.
find_package(Git QUIET)
set(ECOSIM_VERSION_IN "${CMAKE_CURRENT_LIST_DIR}/version.cpp.in")
set(ECOSIM_VERSION_OUT "${CMAKE_BINARY_DIR}/generated/version.cpp")
add_custom_target(ecosim_version_gen
  COMMAND ${CMAKE_COMMAND} -DIN=${ECOSIM_VERSION_IN} -DOUT=${ECOSIM_VERSION_OUT}
          -DSRC=${CMAKE_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_LIST_DIR}/WriteVersion.cmake
  BYPRODUCTS ${ECOSIM_VERSION_OUT}
  COMMENT "Recording the ecosim git revision")
