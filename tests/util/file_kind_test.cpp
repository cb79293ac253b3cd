// Only regular files are read or written (issue 19): a symlink loop, a FIFO, a device or a
// directory is refused with an InputError naming it, before anything would block or run out of
// memory.
#include "util/file_kind.hpp"

#include <sys/stat.h>

#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

TEST(FileKind, RegularFilesAndMissingPathsPass) {
  test::TempDir dir;
  const auto f = dir.write("a.yaml", "x: 1\n");
  std::filesystem::create_symlink(f, dir.path() / "link.yaml");
  EXPECT_NO_THROW(require_regular_if_exists(f, "--config"));
  EXPECT_NO_THROW(require_regular_if_exists(dir.path() / "link.yaml", "--config"));
  EXPECT_NO_THROW(require_regular_if_exists(dir.path() / "missing.yaml", "--config"));
  EXPECT_TRUE(file_exists(f));
  EXPECT_FALSE(file_exists(dir.path() / "missing.yaml"));
}

TEST(FileKind, ASymlinkLoopIsAnInputErrorNotARawFilesystemError) {
  test::TempDir dir;
  const auto loop = dir.path() / "loop.policy";
  std::filesystem::create_symlink("loop.policy", loop);
  EXPECT_THROW_MSG(file_exists(loop), InputError,
                   HasSubstr("loop.policy: cannot read what this path names: Too many levels"));
  EXPECT_THROW_MSG(read_text_file(loop), InputError, HasSubstr("loop.policy"));
}

TEST(FileKind, AFifoADeviceAndADirectoryAreRefusedByName) {
  test::TempDir dir;
  const auto fifo = dir.path() / "p.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_THROW_MSG(require_regular_if_exists(fifo, "record.out"), InputError,
                   HasSubstr("p.fifo: expected a regular file (record.out), found a FIFO"));
  // read_text_file would block on the FIFO and fill memory from /dev/zero.
  EXPECT_THROW_MSG(read_text_file(fifo), InputError, HasSubstr("found a FIFO"));
  EXPECT_THROW_MSG(read_text_file("/dev/zero"), InputError,
                   HasSubstr("/dev/zero: expected a regular file, found a character device"));
  EXPECT_THROW_MSG(read_text_file(dir.path()), InputError, HasSubstr("found a directory"));
}

}  // namespace
}  // namespace ecosim
