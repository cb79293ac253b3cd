// The fuzz targets' inputs in the normal suite (docs/fuzzing.md): every crash input kept in
// tests/data/fuzz-regressions/<target>/ is fed to its reader the way its fuzz target feeds it
// (fuzz/feed/*_feed.hpp), and must end in acceptance or a documented ecosim::Error; every seed of
// fuzz/corpus/<target>/ must still be accepted, so that the fuzzers start from valid files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/feed/campaign_feed.hpp"
#include "fuzz/feed/checkpoint_feed.hpp"
#include "fuzz/feed/csv_map_feed.hpp"
#include "fuzz/feed/drive_cycle_feed.hpp"
#include "fuzz/feed/experiment_config_feed.hpp"
#include "fuzz/feed/policy_file_feed.hpp"
#include "fuzz/feed/training_config_feed.hpp"
#include "fuzz/feed/vehicle_file_feed.hpp"
#include "util/data_dir.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {

namespace fs = std::filesystem;

struct FuzzTarget {
  const char* name;  // as in fuzz/, corpus/ and fuzz-regressions/
  std::function<bool(std::string_view)> feed;
};

const std::vector<FuzzTarget>& fuzz_targets() {
  static const std::vector<FuzzTarget> targets = {
      {"experiment_config", fuzz::feed_experiment_config},
      {"training_config", fuzz::feed_training_config},
      {"campaign", fuzz::feed_campaign},
      {"vehicle_file", fuzz::feed_vehicle_file},
      {"csv_map", fuzz::feed_csv_map},
      {"drive_cycle", fuzz::feed_drive_cycle},
      {"policy_file", fuzz::feed_policy_file},
      {"checkpoint", fuzz::feed_checkpoint},
  };
  return targets;
}

fs::path source_dir() { return data_dir().parent_path(); }

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegressions, EveryKeptCrashInputIsAcceptedOrRejectedWithAnInputError) {
  for (const auto& target : fuzz_targets()) {
    for (const auto& file : files_in(source_dir() / "tests/data/fuzz-regressions" / target.name)) {
      SCOPED_TRACE(file.string());
      const std::string bytes = read_text_file(file);
      EXPECT_NO_THROW((void)target.feed(bytes));
    }
  }
}

TEST(FuzzRegressions, EverySeedOfTheCorpusIsAccepted) {
  for (const auto& target : fuzz_targets()) {
    const auto seeds = files_in(source_dir() / "fuzz/corpus" / target.name);
    EXPECT_FALSE(seeds.empty()) << target.name;
    for (const auto& file : seeds) {
      SCOPED_TRACE(file.string());
      EXPECT_TRUE(target.feed(read_text_file(file)));
    }
  }
}

}  // namespace
}  // namespace ecosim
