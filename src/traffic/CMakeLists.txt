# The narrow traffic interface and its in-memory fake, and the scenario as both SUMO APIs see it
# (sumo_scenario.hpp); no SUMO headers here (libsumo is in src/sumo, libtraci in src/replay).
add_library(ecosim_traffic STATIC ring_road.cpp ring_check.cpp fake_traffic.cpp sumo_scenario.cpp)
target_link_libraries(ecosim_traffic PUBLIC ecosim_util)
ecosim_warnings(ecosim_traffic)
ecosim_layer(ecosim_traffic traffic)
