add_library(ecosim_config STATIC yaml_reader.cpp vehicle_file.cpp)
target_link_libraries(ecosim_config PUBLIC ecosim_powertrain yaml-cpp)
ecosim_warnings(ecosim_config)
