#pragma once
// A small policy file's contents for tests: a level-1 header and the given states.
#include <vector>

#include "policy/policy_file.hpp"

namespace ecosim::test {

inline PolicyFileContents sample_policy(std::vector<PolicyFileState> states) {
  PolicyFileContents c;
  c.header.observations = 11;
  c.header.min_visits = 20;
  c.header.seed = 101;
  c.header.episodes = 50000;
  c.header.name = "level1";
  c.header.ecosim_revision = "abc123";
  c.header.training_config = "seed: 101\n";
  c.states = std::move(states);
  return c;
}

}  // namespace ecosim::test
