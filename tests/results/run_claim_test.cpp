// The run claim: one holder at a time, and no lock file left behind once it ends (issue 33: a
// campaign of 48 cells left 48 files beside its database).
#include "results/run_claim.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

int lock_files(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    n += e.path().filename().string().find(".lock-") != std::string::npos;
  }
  return n;
}

TEST(RunClaim, OneHolderAtATimeAndNoFileLeftBehind) {
  test::TempDir dir;
  const auto db = dir.path() / "r.db";
  {
    const RunClaim first(db, "run 1", {0, 1});
    EXPECT_EQ(lock_files(dir.path()), 1);
    // Another claim of the same run (flock locks are per open file: this is what a second process
    // meets) is refused, naming the run.
    EXPECT_THROW_MSG(RunClaim(db, "run 1", {0, 1}), InputError,
                     HasSubstr("run 1 is being written by another ecosim process"));
    const RunClaim other(db, "run 2", {0, 1});  // another run is free
    EXPECT_EQ(lock_files(dir.path()), 2);
  }
  EXPECT_EQ(lock_files(dir.path()), 0);
  // And the run can be claimed again.
  const RunClaim again(db, "run 1", {0, 1});
  EXPECT_EQ(lock_files(dir.path()), 1);
}

}  // namespace
}  // namespace ecosim
