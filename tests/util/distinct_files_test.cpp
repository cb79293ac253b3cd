// The output rule (issue 19 A): an output is never an input or another output, by canonical path
// or by file identity.
#include "util/distinct_files.hpp"

#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

TEST(DistinctFiles, DifferentFilesPass) {
  test::TempDir dir;
  const auto in = dir.write("in.yaml", "x: 1\n");
  EXPECT_NO_THROW(check_outputs_distinct({{"record.out", dir.path() / "a.db"},
                                          {"training.policy", dir.path() / "a.policy"},
                                          {"unused", {}}},
                                         {{"input config", in}}));
}

TEST(DistinctFiles, TheSameOutputTwiceIsRefusedByItsSpelling) {
  test::TempDir dir;
  // Neither exists yet; ./x/../a.db is a.db.
  EXPECT_THROW_MSG(
      check_outputs_distinct(
          {{"record.out", dir.path() / "a.db"}, {"--junit", dir.path() / "sub" / ".." / "a.db"}},
          {}),
      InputError, HasSubstr("record.out (" + (dir.path() / "a.db").string() + ") and --junit ("));
}

TEST(DistinctFiles, AnOutputOverAnInputIsRefusedThroughLinks) {
  test::TempDir dir;
  const auto in = dir.write("curves.db", "data");
  std::filesystem::create_symlink(in, dir.path() / "sym.db");
  std::filesystem::create_hard_link(in, dir.path() / "hard.db");
  for (const char* name : {"curves.db", "sym.db", "hard.db"}) {
    SCOPED_TRACE(name);
    EXPECT_THROW_MSG(
        check_outputs_distinct({{"training.policy", dir.path() / name}}, {{"input curves", in}}),
        InputError,
        HasSubstr(
            "are the same file: expected every output to be a file of its own, not an input"));
  }
}

}  // namespace
}  // namespace ecosim
