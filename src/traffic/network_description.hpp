#pragma once
// The network as check_ring sees it, read through a SUMO API: libsumo's or libtraci's Edge and
// Lane classes, which have the same static functions in different namespaces (their headers cannot
// be included together, so each caller passes its own).
#include <string>
#include <vector>

#include "traffic/ring_check.hpp"

namespace ecosim {

template <typename EdgeApi, typename LaneApi>
std::vector<EdgeDescription> describe_network() {
  std::vector<EdgeDescription> edges;
  for (const auto& id : EdgeApi::getIDList()) {
    // Junction-internal edges (':...') too: check_ring refuses them by name.
    EdgeDescription e{id, {}, {}};
    const int n = EdgeApi::getLaneNumber(id);
    for (int l = 0; l < n; ++l) {
      const std::string lane = id + "_" + std::to_string(l);
      e.lane_lengths_m.push_back(LaneApi::getLength(lane));
      std::vector<std::string> to;
      for (const auto& link : LaneApi::getLinks(lane)) to.push_back(link.approachedLane);
      e.lane_links.push_back(std::move(to));
    }
    edges.push_back(std::move(e));
  }
  return edges;
}

}  // namespace ecosim
