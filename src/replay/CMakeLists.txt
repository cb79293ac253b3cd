# Replay of stored episodes in sumo-gui (or plain sumo) through libtraci. libtraci and libsumo
# declare the same API in different namespaces and cannot be included in one translation unit;
# only traci_replay.cpp and sumo_process.cpp include libtraci.
find_package(SUMO REQUIRED CONFIG HINTS /usr/share/sumo/cmake)
add_library(ecosim_replay STATIC traci_replay.cpp sumo_process.cpp)
target_link_libraries(ecosim_replay PUBLIC ecosim_results PRIVATE SUMO::libtracicpp)
ecosim_warnings(ecosim_replay)
ecosim_layer(ecosim_replay replay)
