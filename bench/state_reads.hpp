#pragma once
// Arm (e) of cosim_step_bench: the ways libsumo offers to read the state of every vehicle after a
// step, timed against the step alone (docs/performance.md, "Reading state").
#include <vector>

#include "sumo/sumo_traffic.hpp"

namespace ecosim::bench {

// Runs `episodes` (placements) of `steps` steps with every vehicle at `speed` (set once, as arm
// (a)) for each way of reading, `reps` times alternating, and prints the median cost per step and
// per vehicle read, and whether every way read the same values.
void compare_state_reads(SumoTraffic& traffic, const std::vector<std::vector<Placement>>& episodes,
                         int steps, double speed, int reps);

}  // namespace ecosim::bench
