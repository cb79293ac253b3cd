find_package(SUMO REQUIRED CONFIG HINTS /usr/share/sumo/cmake)
add_library(ecosim_sumo STATIC sumo_traffic.cpp scenario_files.cpp)
target_link_libraries(ecosim_sumo PUBLIC ecosim_traffic PRIVATE SUMO::libsumocpp)
ecosim_warnings(ecosim_sumo)
