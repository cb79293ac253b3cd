#pragma once
// The five neighbours a driver observes (spec section 3): the nearest vehicle in front in its own
// lane, and the nearest in front of / behind it in each adjacent lane. "In front" in an adjacent
// lane means a centre ahead of or level with the driver's centre; "behind" strictly behind.
// A vehicle is in every lane its footprint overlaps: one changing lane is in both the lane it
// left and its target (FSM17: the front-centre car is the nearest whose outline overlaps the
// driver's lane, so one car cutting in can be front and front-right at once). The driver's own
// lane is its lane index (its target, from the middle of a change of 2 s).
#include <array>
#include <vector>

#include "traffic/traffic.hpp"

namespace ecosim {

enum class Neighbour { Front = 0, FrontLeft, FrontRight, RearLeft, RearRight };
inline constexpr int kNeighbourCount = 5;

struct NeighbourInfo {
  bool present = false;  // a vehicle within the horizon in an existing lane
  double gap_m = 0;      // bumper to bumper along the ring; negative when the two overlap
  double rate_mps = 0;   // d gap / dt from the two speeds
};

struct NeighbourScan {
  std::array<NeighbourInfo, kNeighbourCount> n;
  bool left_overlap = false;  // a car in the left lane overlaps longitudinally (parallel)
  bool right_overlap = false;
  bool own_overlap = false;  // another car in the own lane overlaps longitudinally (FSM: no room
                             // left in the target of a change under way)
  const NeighbourInfo& operator[](Neighbour k) const { return n[static_cast<std::size_t>(k)]; }
};

// Neighbours of vehicle `self` among `states`, considering only those with active[j] true.
// Vehicles farther than horizon_m (bumper to bumper) are not present. O(number of vehicles).
// Of several vehicles at the same distance, the one with the lowest index is the neighbour.
NeighbourScan scan_neighbours(const std::vector<VehicleState>& states,
                              const std::vector<char>& active, int self, const RingRoad& road,
                              double vehicle_length_m, double horizon_m);

// The scans of all vehicles at once: out[i] is bit for bit scan_neighbours(states, active, i, ...)
// for every i with active[i], and an empty NeighbourScan for the others; out is resized to
// states.size(). Sorts each lane's vehicles by ring position once, so that a vehicle's neighbours
// are the entries next to it: O(n log n) for all n vehicles against O(n^2) for n scans.
void scan_all_neighbours(const std::vector<VehicleState>& states, const std::vector<char>& active,
                         const RingRoad& road, double vehicle_length_m, double horizon_m,
                         std::vector<NeighbourScan>& out);

}  // namespace ecosim
