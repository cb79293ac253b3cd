#include "traffic/ring_check.hpp"

#include <cmath>
#include <map>

#include "util/errors.hpp"
#include "util/number_text.hpp"

namespace ecosim {

namespace {

// SUMO 1.15 aborts on an assertion when cars cross junction-internal lanes on the ring (spec
// section 1): refuse them before any work (issue 19 E), naming a few.
void refuse_internal_edges(const std::vector<EdgeDescription>& edges, const std::string& source) {
  std::string internal;
  int internal_count = 0;
  for (const auto& e : edges) {
    if (e.id.empty() || e.id[0] != ':') continue;
    if (++internal_count <= 3) internal += (internal.empty() ? "'" : ", '") + e.id + "'";
  }
  if (internal_count > 0) {
    throw InputError(source +
                     ": expected a network without junction-internal lanes (build it "
                     "with netconvert --no-internal-links: SUMO 1.15 aborts on them), "
                     "found " +
                     std::to_string(internal_count) + " internal edge" +
                     (internal_count == 1 ? "" : "s") + " (" + internal +
                     (internal_count > 3 ? ", ..." : "") + ")");
  }
}

// Every edge has `lanes` lanes of one length.
void check_lanes(const std::vector<EdgeDescription>& edges, int lanes,
                 const std::string& expected) {
  for (const auto& e : edges) {
    const auto n = static_cast<int>(e.lane_lengths_m.size());
    if (n != lanes) {
      throw InputError(expected + "edge '" + e.id + "' with " + std::to_string(n) + " lane" +
                       (n == 1 ? "" : "s"));
    }
    for (int l = 1; l < n; ++l) {
      if (std::abs(e.lane_lengths_m[static_cast<std::size_t>(l)] - e.lane_lengths_m[0]) > 1e-6) {
        throw InputError(expected + "edge '" + e.id + "' whose lanes differ in length (" +
                         number_text(e.lane_lengths_m[0]) + " m and " +
                         number_text(e.lane_lengths_m[static_cast<std::size_t>(l)]) + " m)");
      }
    }
  }
}

// The edge that every lane l of `e` leads to, on its lane l (exactly one link each).
std::string next_edge_of(const EdgeDescription& e, int lanes, const std::string& expected) {
  std::string next_edge;
  for (int l = 0; l < lanes; ++l) {
    const auto& links = e.lane_links[static_cast<std::size_t>(l)];
    const std::string lane_id = e.id + "_" + std::to_string(l);
    if (links.size() != 1) {
      throw InputError(expected + "lane '" + lane_id + "' leading to " +
                       std::to_string(links.size()) + " lanes (expected exactly 1)");
    }
    const auto cut = links[0].rfind('_');
    const std::string to_edge = links[0].substr(0, cut);
    const std::string to_index = cut == std::string::npos ? "" : links[0].substr(cut + 1);
    if (to_index != std::to_string(l)) {
      throw InputError(expected + "lane '" + lane_id + "' leading to lane '" + links[0] +
                       "' (expected lane index " + std::to_string(l) + ")");
    }
    if (l == 0) next_edge = to_edge;
    if (to_edge != next_edge) {
      throw InputError(expected + "edge '" + e.id + "' branching to '" + next_edge + "' and '" +
                       to_edge + "'");
    }
  }
  return next_edge;
}

}  // namespace

RingRoad check_ring(const std::vector<EdgeDescription>& edges, int lanes,
                    const std::string& source) {
  const std::string expected =
      source + ": expected one closed ring of " + std::to_string(lanes) + "-lane edges, found ";
  if (edges.empty()) throw InputError(expected + "no edges");
  refuse_internal_edges(edges, source);
  check_lanes(edges, lanes, expected);
  std::map<std::string, std::size_t> by_id;
  for (std::size_t i = 0; i < edges.size(); ++i) by_id[edges[i].id] = i;
  // Follow lane 0 from the first edge; each lane l must lead to lane l of one next edge only.
  RingRoad road;
  road.lanes = lanes;
  std::vector<char> seen(edges.size(), 0);
  std::size_t cur = 0;
  double offset = 0;
  while (!seen[cur]) {
    seen[cur] = 1;
    const EdgeDescription& e = edges[cur];
    road.edges.push_back(e.id);
    road.edge_offset_m.push_back(offset);
    road.edge_length_m.push_back(e.lane_lengths_m[0]);
    offset += e.lane_lengths_m[0];
    const std::string next_edge = next_edge_of(e, lanes, expected);
    const auto it = by_id.find(next_edge);
    if (it == by_id.end())
      throw InputError(expected + "a link to unknown edge '" + next_edge + "'");
    cur = it->second;
  }
  if (cur != 0) {
    throw InputError(expected + "a loop that does not return to edge '" + edges[0].id +
                     "' (it closes at '" + edges[cur].id + "')");
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (!seen[i]) throw InputError(expected + "edge '" + edges[i].id + "' off the ring");
  }
  road.circumference_m = offset;
  return road;
}

}  // namespace ecosim
