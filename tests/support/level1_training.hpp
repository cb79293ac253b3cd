#pragma once
// A short level-1 training for the trainer's tests (tests/training) and the train command's
// (tests/cli): its configuration, and the check that two trainings ended alike.
#include <filesystem>

#include "support/temp_dir.hpp"

namespace ecosim::test {

// A level-1 training configuration against level-0 traffic, writing into `dir` (curves.db,
// level1.policy and its checkpoint).
std::filesystem::path level1_config(const TempDir& dir, int episodes, int block = 50,
                                    int checkpoint = 100);

// The trainings in directories `a` and `b` ended alike: the same policy table (observation,
// visits, probabilities) and the same learning curve. (The files differ in the training
// configuration text, which names each temp dir.)
void expect_same_training(const TempDir& a, const TempDir& b);

}  // namespace ecosim::test
