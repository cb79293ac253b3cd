# The narrow traffic interface and its in-memory fake; no SUMO here (that is src/sumo).
add_library(ecosim_traffic STATIC ring_road.cpp ring_check.cpp fake_traffic.cpp)
target_link_libraries(ecosim_traffic PUBLIC ecosim_util)
ecosim_warnings(ecosim_traffic)
