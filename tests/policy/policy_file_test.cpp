#include "policy/policy_file.hpp"

#include <fstream>

#include "policy/level0_policy.hpp"
#include "support/error_matchers.hpp"
#include "support/sample_policy.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

PolicyFileContents sample() {
  return test::sample_policy(
      {{7, 25, {0.5f, 0.5f, 0, 0, 0, 0, 0}}, {177146, 100, {0, 0, 0, 0, 0, 0, 1.0f}}});
}

TEST(PolicyFile, RoundTrip) {
  test::TempDir dir;
  const auto path = dir.path() / "p.policy";
  write_policy_file(path, sample());
  const auto back = read_policy_file(path);
  EXPECT_EQ(back.header.name, "level1");
  EXPECT_EQ(back.header.observations, 11u);
  EXPECT_EQ(back.header.seed, 101u);
  EXPECT_EQ(back.header.episodes, 50000u);
  EXPECT_EQ(back.header.min_visits, 20u);
  EXPECT_EQ(back.header.ecosim_revision, "abc123");
  EXPECT_EQ(back.header.training_config, "seed: 101\n");
  ASSERT_EQ(back.states.size(), 2u);
  EXPECT_EQ(back.states[1].observation, 177146u);
  EXPECT_EQ(back.states[1].visits, 100u);
  EXPECT_EQ(back.states[0].pi[1], 0.5f);
  const auto p = load_policy(path, 11, std::make_shared<Level0Policy>());
  EXPECT_EQ(p->size(), 2u);
  EXPECT_NE(p->row(7), nullptr);
}

void corrupt(const std::filesystem::path& path, std::size_t keep, int flip = -1) {
  std::string data = read_text_file(path);
  if (flip >= 0) data[static_cast<std::size_t>(flip)] ^= 0x40;
  data.resize(std::min(keep, data.size()));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << data;
}

TEST(PolicyFile, TruncatedFileIsNamed) {
  test::TempDir dir;
  const auto path = dir.path() / "p.policy";
  write_policy_file(path, sample());
  corrupt(path, std::filesystem::file_size(path) - 10);
  EXPECT_THROW_MSG(
      read_policy_file(path), InputError,
      HasSubstr("p.policy: checksum mismatch: the policy file is truncated or corrupt"));
  corrupt(path, 6);
  EXPECT_THROW_MSG(read_policy_file(path), InputError, HasSubstr("not an ecosim policy file"));
}

TEST(PolicyFile, FlippedByteIsAChecksumMismatch) {
  test::TempDir dir;
  const auto path = dir.path() / "p.policy";
  write_policy_file(path, sample());
  corrupt(path, 1u << 20, 70);
  EXPECT_THROW_MSG(read_policy_file(path), InputError, HasSubstr("checksum mismatch"));
}

TEST(PolicyFile, WrongSpaceIsNamed) {
  test::TempDir dir;
  const auto path = dir.path() / "p.policy";
  write_policy_file(path, sample());
  EXPECT_THROW_MSG(load_policy(path, 13, std::make_shared<Level0Policy>()), InputError,
                   HasSubstr("p.policy: a policy over 11 observations, expected 13"));
  auto bad = sample();
  bad.header.observations = 12;
  write_policy_file(path, bad);
  EXPECT_THROW_MSG(read_policy_file(path), InputError, HasSubstr("an observation space of 12"));
  bad = sample();
  bad.states[0].observation = 177147;  // 3^11
  write_policy_file(path, bad);
  EXPECT_THROW_MSG(read_policy_file(path), InputError, HasSubstr("outside the space of 3^11"));
  bad = sample();
  bad.states[0].pi = {0.5f, 0, 0, 0, 0, 0, 0};
  write_policy_file(path, bad);
  EXPECT_THROW_MSG(read_policy_file(path), InputError, HasSubstr("probabilities sum to 0.5"));
  // Issue 19: a repeated observation index was accepted (the checkpoint reader refused it).
  bad = sample();
  ASSERT_GE(bad.states.size(), 2u);
  bad.states[1].observation = bad.states[0].observation;
  write_policy_file(path, bad);
  EXPECT_THROW_MSG(read_policy_file(path), InputError,
                   HasSubstr("state 1 repeats observation index " +
                             std::to_string(bad.states[0].observation) + " (first at state 0)"));
}

TEST(PolicyFile, MissingFileIsAnInputError) {
  EXPECT_THROW(read_policy_file("/nonexistent.policy"), InputError);
}

}  // namespace
}  // namespace ecosim
