#include "traffic/ring_check.hpp"

#include "support/error_matchers.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

EdgeDescription edge(const std::string& id, const std::string& next, int lanes = 3,
                     double len = 125) {
  EdgeDescription e{id, {}, {}};
  for (int l = 0; l < lanes; ++l) {
    e.lane_lengths_m.push_back(len);
    e.lane_links.push_back({next + "_" + std::to_string(l)});
  }
  return e;
}

TEST(RingCheck, AcceptsAClosedRingAndComputesOffsets) {
  const auto r =
      check_ring({edge("e0", "e1"), edge("e1", "e2"), edge("e2", "e0", 3, 250)}, 3, "s.cfg");
  EXPECT_DOUBLE_EQ(r.circumference_m, 500);
  EXPECT_EQ(r.edges, (std::vector<std::string>{"e0", "e1", "e2"}));
  EXPECT_EQ(r.edge_offset_m, (std::vector<double>{0, 125, 250}));
  EXPECT_EQ(r.locate(260).first, 2u);
  EXPECT_DOUBLE_EQ(r.locate(260).second, 10);
}

// Issue 19 E: a ring built with junction-internal lanes passed and failed mid-run.
TEST(RingCheck, JunctionInternalLanesAreRefusedByName) {
  EXPECT_THROW_MSG(
      check_ring({edge("e0", "e1"), edge(":n1_0", "e1", 1, 0.4), edge("e1", "e0")}, 3, "s.cfg"),
      InputError,
      HasSubstr("s.cfg: expected a network without junction-internal lanes (build it "
                "with netconvert --no-internal-links: SUMO 1.15 aborts on them), "
                "found 1 internal edge (':n1_0')"));
}

TEST(RingCheck, WrongLaneCountIsNamed) {
  EXPECT_THROW_MSG(
      check_ring({edge("e0", "e1"), edge("e1", "e0", 2)}, 3, "s.cfg"), InputError,
      HasSubstr("s.cfg: expected one closed ring of 3-lane edges, found edge 'e1' with 2 lanes"));
}

TEST(RingCheck, DeadEndIsNamed) {
  auto e1 = edge("e1", "e0");
  e1.lane_links[2].clear();
  EXPECT_THROW_MSG(check_ring({edge("e0", "e1"), e1}, 3, "s.cfg"), InputError,
                   HasSubstr("lane 'e1_2' leading to 0 lanes"));
}

TEST(RingCheck, LaneIndexChangeIsNamed) {
  auto e0 = edge("e0", "e1");
  e0.lane_links[0] = {"e1_1"};
  EXPECT_THROW_MSG(check_ring({e0, edge("e1", "e0")}, 3, "s.cfg"), InputError,
                   HasSubstr("lane 'e0_0' leading to lane 'e1_1' (expected lane index 0)"));
}

TEST(RingCheck, EdgesOffTheRingAreNamed) {
  EXPECT_THROW_MSG(check_ring({edge("e0", "e1"), edge("e1", "e0"), edge("spur", "e0")}, 3, "s.cfg"),
                   InputError, HasSubstr("edge 'spur' off the ring"));
}

TEST(RingCheck, StraightRoadIsNotARing) {
  auto road = edge("hw", "x");
  for (auto& l : road.lane_links) l.clear();
  EXPECT_THROW_MSG(check_ring({road}, 3, "s.cfg"), InputError, HasSubstr("leading to 0 lanes"));
}

TEST(RingRoad, WrapAndDelta) {
  EXPECT_DOUBLE_EQ(wrap_ring(-1, 500), 499);
  EXPECT_DOUBLE_EQ(wrap_ring(501, 500), 1);
  EXPECT_DOUBLE_EQ(ring_delta(490, 10, 500), 20);
  EXPECT_DOUBLE_EQ(ring_delta(10, 490, 500), -20);
  EXPECT_DOUBLE_EQ(ring_delta(0, 250, 500), 250);
}

}  // namespace
}  // namespace ecosim
