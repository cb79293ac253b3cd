#pragma once
// The anatomy of an ego collision (issue 32): who moved, which way a rear-end went, the other car's
// level, what the ego did at the fatal step and when its last lane change started, and the room in
// the target lane when the mover's change started. Computed by the episode loop from what it holds
// anyway (every vehicle's last lane change, the decisions' neighbour scans), so that it is there
// with `record.steps: none` too.
#include <optional>
#include <string_view>

#include "driving/neighbours.hpp"

namespace ecosim {

// Who was changing lane in the fatal step: a change under way (started within the last lane-change
// duration) or any sideways motion in the step (a change taken back).
enum class CollisionMover { Ego, Other, Both, Neither };
std::string_view collision_mover_name(CollisionMover m);  // "ego", "other", "both", "neither"

// A vehicle's last lane change as it started: the decision step, the ego's action and FSM mode
// there (-1: none; cars' are not kept), and its target lane's front and rear neighbours then.
struct LaneChangeStart {
  int step = -1;
  int action = -1, mode = -1;
  NeighbourInfo target_front, target_rear;
};

struct CollisionAnatomy {
  CollisionMover mover = CollisionMover::Neither;
  // Both moved: the other car's change started this many steps after the ego's (negative: before).
  std::optional<int> change_steps_apart;
  // A rear-end: true when the other car came from behind the ego, false when the ego ran into
  // the car ahead (the order at the start of the fatal step).
  std::optional<bool> struck_from_behind;
  int other_level = -1;                       // 0, 1 or 2
  int ego_action = -1, ego_mode = -1;         // at the fatal step (mode: the FSM's, else -1)
  std::optional<LaneChangeStart> ego_change;  // the ego's last lane change, if it made one
  // The change the room is reported for: the ego's when it moved, else the other car's when it
  // moved, else none; and the room in its target lane when it started.
  std::optional<CollisionMover> change_of;  // Ego or Other
  std::optional<LaneChangeStart> change;
};

}  // namespace ecosim
