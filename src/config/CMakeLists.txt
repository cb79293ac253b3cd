# Reading configuration: the typed YAML reader, the key tables built on it, the vehicle file.
add_library(ecosim_config STATIC yaml_reader.cpp key_sections.cpp key_values.cpp vehicle_file.cpp)
target_link_libraries(ecosim_config PUBLIC ecosim_powertrain yaml-cpp)
ecosim_warnings(ecosim_config)
ecosim_layer(ecosim_config config)
