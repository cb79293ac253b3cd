// Binary files written atomically: an unwritable place is reported with the system's reason, and
// no temporary file is left (issue 12, item 9).
#include "util/binary_io.hpp"

#include <sys/stat.h>

#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "support/unprivileged.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::AllOf;
using ::testing::HasSubstr;

// In a directory the process may not write: the reason is in the message, no .tmp remains, and
// check_can_write says so before any work.
TEST(BinaryIo, AnUnwritableDirectoryIsReportedWithItsReasonAndLeavesNoTemporaryFile) {
  test::TempDir dir;
  const auto ro = dir.path() / "ro";
  std::filesystem::create_directory(ro);
  chmod(ro.c_str(), 0555);
  const int code = test::run_unprivileged([&] {
    int result = 0;
    try {
      ByteWriter w;
      w.put(std::uint32_t{7});
      w.write_with_checksum(ro / "a.policy");
      result |= 1;
    } catch (const Error& e) {
      if (std::string(e.what()).find("Permission denied") == std::string::npos) result |= 2;
    }
    try {
      check_can_write(ro / "b.checkpoint", "checkpoint");
      result |= 4;
    } catch (const Error& e) {
      const std::string m = e.what();
      if (m.find("cannot write the checkpoint") == std::string::npos ||
          m.find("Permission denied") == std::string::npos) {
        result |= 8;
      }
    }
    return result;
  });
  chmod(ro.c_str(), 0755);
  EXPECT_EQ(code, 0) << "1, 4: wrote; 2, 8: message without the reason";
  EXPECT_TRUE(std::filesystem::is_empty(ro));
}

TEST(BinaryIo, CheckCanWriteMakesTheDirectoryAndLeavesNothing) {
  test::TempDir dir;
  const auto file = dir.path() / "new" / "sub" / "p.policy";
  check_can_write(file, "policy file");
  EXPECT_TRUE(std::filesystem::is_directory(file.parent_path()));
  EXPECT_TRUE(std::filesystem::is_empty(file.parent_path()));
}

}  // namespace
}  // namespace ecosim
