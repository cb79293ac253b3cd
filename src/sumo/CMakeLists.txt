# SumoTraffic: the Traffic interface over libsumo, in-process; the only library that includes
# libsumo (the scenario it expects is described in traffic/sumo_scenario).
find_package(SUMO REQUIRED CONFIG HINTS /usr/share/sumo/cmake)
find_package(pugixml REQUIRED)  # the .sumocfg read as XML, as SUMO reads it (scenario_files.cpp)
# The files a .sumocfg names, read without SUMO: the plan layer links this, not libsumo.
add_library(ecosim_scenario_files STATIC scenario_files.cpp)
target_link_libraries(ecosim_scenario_files PUBLIC ecosim_util PRIVATE pugixml::pugixml)
ecosim_warnings(ecosim_scenario_files)
ecosim_layer(ecosim_scenario_files sumo)
add_library(ecosim_sumo STATIC sumo_traffic.cpp)
target_link_libraries(ecosim_sumo PUBLIC ecosim_traffic PRIVATE SUMO::libsumocpp)
ecosim_warnings(ecosim_sumo)
ecosim_layer(ecosim_sumo sumo)
