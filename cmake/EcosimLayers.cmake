# The layers of src/ as the compiler sees them. Every library's headers are found through an
# include root of its own folder only (build/layer-include/<folder>/<folder> -> src/<folder>),
# given PUBLIC: a target sees the folders of itself and of the libraries it links, directly or
# through them, and nothing else. An include of a layer the target does not link (an upper one,
# or a library linked PRIVATE by a dependency) fails to compile with "No such file or directory",
# in src/ as in tests/ (tests/CMakeLists.txt: one test executable per layer, linking that layer).
function(ecosim_layer target folder)
  set(root "${PROJECT_BINARY_DIR}/layer-include/${folder}")
  if(NOT EXISTS "${root}/${folder}")
    file(MAKE_DIRECTORY "${root}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/src/${folder}" "${root}/${folder}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "${root}")
endfunction()
