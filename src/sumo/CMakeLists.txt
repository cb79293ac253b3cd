# SumoTraffic: the Traffic interface over libsumo, in-process; the only library that includes
# libsumo (the scenario it expects is described in traffic/sumo_scenario).
find_package(SUMO REQUIRED CONFIG HINTS /usr/share/sumo/cmake)
add_library(ecosim_sumo STATIC sumo_traffic.cpp scenario_files.cpp)
find_package(pugixml REQUIRED)  # the .sumocfg read as XML, as SUMO reads it (scenario_files.cpp)
target_link_libraries(ecosim_sumo PUBLIC ecosim_traffic PRIVATE SUMO::libsumocpp pugixml::pugixml)
ecosim_warnings(ecosim_sumo)
