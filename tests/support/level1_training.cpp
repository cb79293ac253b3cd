#include "support/level1_training.hpp"

#include <gtest/gtest.h>

#include <string>

#include "policy/policy_file.hpp"
#include "support/db_dump.hpp"
#include "support/scenario_builder.hpp"
#include "util/data_dir.hpp"

namespace ecosim::test {

std::filesystem::path level1_config(const TempDir& dir, int episodes, int block, int checkpoint) {
  return dir.write(
      "level1.train.yaml",
      "scenario: " + shipped_scenario().string() +
          "\nseed: 11\nepisodes: " + std::to_string(episodes) +
          "\nepisode_steps: 100\ntraffic: {cars: [21, 30], mix: {level0: 1, level1: "
          "0, level2: 0}}\nego: {vehicle: " +
          (data_dir() / "vehicles/leaf40/vehicle.yaml").string() +
          "}\nreward: {w5: 0}\nrecord: {steps: none, out: curves.db}\n"
          "training: {name: level1, observations: 11, min_visits: 5, block_episodes: " +
          std::to_string(block) + ", checkpoint_episodes: " + std::to_string(checkpoint) +
          ", policy: level1.policy}\n");
}

void expect_same_training(const TempDir& a, const TempDir& b) {
  const auto pa = read_policy_file(a.path() / "level1.policy");
  const auto pb = read_policy_file(b.path() / "level1.policy");
  EXPECT_EQ(pa.header.episodes, pb.header.episodes);
  EXPECT_EQ(pa.header.seed, pb.header.seed);
  ASSERT_EQ(pa.states.size(), pb.states.size());
  for (std::size_t i = 0; i < pa.states.size(); ++i) {
    EXPECT_EQ(pa.states[i].observation, pb.states[i].observation);
    EXPECT_EQ(pa.states[i].visits, pb.states[i].visits);
    EXPECT_EQ(pa.states[i].pi, pb.states[i].pi);
  }
  EXPECT_EQ(dump_table(a.path() / "curves.db", "training_blocks", "block"),
            dump_table(b.path() / "curves.db", "training_blocks", "block"));
}

}  // namespace ecosim::test
