#pragma once
// Tiny SUMO scenarios for integration tests, built with netconvert into a temp dir: a ring of
// `edges` quarter-ish arcs with `lanes` lanes, or a straight road. Each has a vehicles.rou.xml
// with the 'car' and 'ego' types and a scenario.sumocfg.
#include <filesystem>

#include "support/temp_dir.hpp"

namespace ecosim::test {

std::filesystem::path build_ring_scenario(const TempDir& dir, int lanes,
                                          double circumference_m = 500);
std::filesystem::path build_straight_scenario(const TempDir& dir, int lanes = 3);
// The shipped scenario (sumo_scenarios/highway3/scenario.sumocfg) in the source tree.
std::filesystem::path shipped_scenario();
// tests/data/level0-experiment.yaml: the shipped scenario with every driver on the level-0 rule.
std::filesystem::path level0_experiment();

}  // namespace ecosim::test
