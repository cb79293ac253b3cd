#pragma once
// Geometric collision detection, the source of truth (spec section 2). Two footprints (length L,
// width w) collide when they overlap longitudinally (|ds| < L) and laterally (|dy| < w, from the
// lateral positions lane * lane width + offset) at the end of the step or at its middle (ds and dy
// the means of their values at the start and the end: this catches two cars that swap lanes
// within one step); and two vehicles that overlap laterally at the start and at the end collide
// when their order reversed within the step (pass-through). SUMO's own report is only a
// cross-check: it misses the lane swap.
#include <string_view>
#include <vector>

#include "traffic/traffic.hpp"

namespace ecosim {

enum class CollisionKind {
  RearEnd,      // overlap, and neither vehicle moved sideways in this step
  Merge,        // overlap, and at least one of them moved sideways in this step
  LaneSwap,     // both moved sideways and their lateral order reversed in this step
  PassThrough,  // no overlap at the end, but the order in a shared lane reversed
};
std::string_view collision_kind_name(CollisionKind k);  // "rear_end", "merge", ...

struct Collision {
  int a, b;  // a < b
  CollisionKind kind;
  int lane;  // the lane where it happened: one both overlap at the end, else at the start
};

// States before and after one step; only pairs with active[i] && active[j] are checked.
std::vector<Collision> detect_collisions(const std::vector<VehicleState>& before,
                                         const std::vector<VehicleState>& after,
                                         const std::vector<char>& active, const RingRoad& road,
                                         double vehicle_length_m, double vehicle_width_m);

}  // namespace ecosim
