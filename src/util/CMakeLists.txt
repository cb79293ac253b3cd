# Utilities every layer may use: errors, CSV, text files, RNG streams, binary I/O and CRC-32, the
# version, provenance of inputs (input_file.hpp).
add_library(ecosim_util STATIC canonical_path.cpp distinct_files.cpp file_kind.cpp whole_numbers.cpp csv_table.cpp text_file.cpp data_dir.cpp utc_time.cpp number_text.cpp rng.cpp binary_io.cpp ${ECOSIM_VERSION_OUT})
add_dependencies(ecosim_util ecosim_version_gen)
find_package(ZLIB REQUIRED)
target_link_libraries(ecosim_util PRIVATE ZLIB::ZLIB)
target_compile_definitions(ecosim_util PRIVATE ECOSIM_SOURCE_DATA_DIR="${ECOSIM_SOURCE_DATA_DIR}"
                                               ECOSIM_SOURCE_TOOLS_DIR="${ECOSIM_SOURCE_TOOLS_DIR}")
ecosim_warnings(ecosim_util)
ecosim_layer(ecosim_util util)
