#pragma once
// Small builders for hand-made traffic snapshots on a test ring (500 m, 3 lanes, 6 m cars).
#include <vector>

#include "traffic/fake_traffic.hpp"

namespace ecosim::test {

inline constexpr double kRing = 500.0;
inline constexpr double kCar = 6.0;
inline constexpr double kCarWidth = 2.0;
inline constexpr double kHalfLane = 1.8;  // the offset of a car on a lane line

inline RingRoad ring3() { return make_test_ring(kRing, 3); }

struct Snapshot {
  std::vector<VehicleState> states;
  std::vector<char> active;
  // `lateral`: the offset from the lane's centre, + left (-+1.8: on a line, mid-change).
  int add(double s, int lane, double speed, double lateral = 0) {
    states.push_back({s, lane, speed, lateral});
    active.push_back(1);
    return static_cast<int>(states.size()) - 1;
  }
};

}  // namespace ecosim::test
