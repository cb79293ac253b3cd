#pragma once
// Geometric collision detection, the source of truth (spec section 2). At the end of a step two
// footprints collide when they overlap longitudinally in a common lane, where a vehicle that
// changed lane during the step occupies both its old and its new lane; and two vehicles in one
// lane collide when their order reversed within the step (pass-through). SUMO's own report is only
// a cross-check: it misses the lane swap.
#include <string_view>
#include <vector>

#include "traffic/traffic.hpp"

namespace ecosim {

enum class CollisionKind {
  RearEnd,      // overlap in a lane that neither vehicle entered or left in this step
  Merge,        // overlap in a lane at least one of them moved into (or out of) in this step
  LaneSwap,     // the two exchanged lanes in this step
  PassThrough,  // no overlap at the end, but the order in a shared lane reversed
};
std::string_view collision_kind_name(CollisionKind k);  // "rear_end", "merge", ...

struct Collision {
  int a, b;  // a < b
  CollisionKind kind;
  int lane;  // the lane where it happened
};

// States before and after one step; only pairs with active[i] && active[j] are checked.
std::vector<Collision> detect_collisions(const std::vector<VehicleState>& before,
                                         const std::vector<VehicleState>& after,
                                         const std::vector<char>& active, const RingRoad& road,
                                         double vehicle_length_m);

}  // namespace ecosim
