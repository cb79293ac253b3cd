#pragma once
// Checks that a road network is one closed ring of equal multi-lane edges, as the co-simulation
// needs (spec section 1), and builds its RingRoad. Works on a plain description of the network so
// that it can be tested without SUMO.
#include <string>
#include <vector>

#include "traffic/ring_road.hpp"

namespace ecosim {

struct EdgeDescription {
  std::string id;
  std::vector<double> lane_lengths_m;                // lane 0 first
  std::vector<std::vector<std::string>> lane_links;  // per lane: the lane ids it leads to
};

// Throws InputError naming junction-internal edges (ids ':...'), which the ring must not have;
// else "<source>: expected one closed ring of <lanes>-lane edges, found ..." naming what is wrong:
// an edge with another lane count, lanes of different length, a lane that leads nowhere or to
// several lanes or to another lane index, a branch, or edges off the ring.
RingRoad check_ring(const std::vector<EdgeDescription>& edges, int lanes,
                    const std::string& source);

}  // namespace ecosim
