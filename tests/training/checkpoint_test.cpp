#include "training/checkpoint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "util/binary_io.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {

using ::testing::HasSubstr;

const std::string kIdentity = "seed: 1\n";

// A checkpoint of a learner that has seen three observations.
std::filesystem::path written_checkpoint(const test::TempDir& dir) {
  JaakkolaLearner learner;
  learner.begin_episode();
  for (std::uint32_t o : {3u, 5u, 8u}) learner.update(o, Action::Accelerate, 1.0);
  const auto path = dir.path() / "train.checkpoint";
  write_checkpoint(path, kIdentity, 40, learner);
  return path;
}

// Rewrites the file with `patch` applied to its bytes and a matching CRC-32, as a file corrupted
// before its checksum was computed would be.
void patch_with_valid_checksum(const std::filesystem::path& path,
                               void (*patch)(std::string& body)) {
  std::string bytes = read_text_file(path);
  bytes.resize(bytes.size() - 4);
  patch(bytes);
  const std::uint32_t crc = crc32_of(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&crc), 4);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Where the entry count is: magic, version, identity (length and bytes), episodes, steps, reward.
std::size_t entry_count_offset() { return 8 + 4 + 4 + kIdentity.size() + 8 + 8 + 8; }

TEST(Checkpoint, RestoresTheEpisodesAndTheTable) {
  test::TempDir dir;
  const auto path = written_checkpoint(dir);
  JaakkolaLearner learner;
  EXPECT_EQ(read_checkpoint(path, kIdentity, learner), 40u);
  EXPECT_EQ(learner.table().size(), 3u);
  EXPECT_EQ(learner.steps(), 3u);
}

// Found by fuzz/checkpoint_fuzz.cpp: the count was reserved before it was checked, so a corrupt
// count threw std::length_error (or asked for terabytes) instead of naming the file.
TEST(Checkpoint, AnEntryCountTheFileDoesNotHoldIsAnInputError) {
  test::TempDir dir;
  const auto path = written_checkpoint(dir);
  patch_with_valid_checksum(path, [](std::string& body) {
    const std::uint64_t huge = std::uint64_t{1} << 60;
    std::memcpy(body.data() + entry_count_offset(), &huge, 8);
  });
  JaakkolaLearner learner;
  EXPECT_THROW_MSG(read_checkpoint(path, kIdentity, learner), InputError,
                   HasSubstr(path.string() + ": the header announces 1152921504606846976 entries"));
}

TEST(Checkpoint, AGreedyActionOutsideTheActionsIsAnInputError) {
  test::TempDir dir;
  const auto path = written_checkpoint(dir);
  // The last byte before the checksum is the last entry's greedy action.
  patch_with_valid_checksum(path, [](std::string& body) { body.back() = 9; });
  JaakkolaLearner learner;
  EXPECT_THROW_MSG(read_checkpoint(path, kIdentity, learner), InputError,
                   HasSubstr("greedy action 9, expected -1 (none) or an action 0..6"));
}

}  // namespace
}  // namespace ecosim
