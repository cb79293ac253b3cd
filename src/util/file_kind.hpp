#pragma once
// What kind of file a path names, checked before it is opened (issue 19): a FIFO blocks the reader
// forever, /dev/zero never ends, a symlink loop throws a raw filesystem error. ecosim reads and
// writes regular files only, and says so, naming the file.
#include <filesystem>
#include <string>

namespace ecosim {

// True when `path` names something (after symlinks); false when it does not exist. Throws
// InputError naming the file when its status cannot be read (a symlink loop, a permission denied on
// a directory on the way).
bool file_exists(const std::filesystem::path& path);

// Throws InputError "<path>: expected a regular file (<what>, when not empty), found a FIFO;
// nothing was read or written" when `path` exists and is not a regular file (after symlinks). A
// missing path passes: whether one may be missing is the caller's rule.
void require_regular_if_exists(const std::filesystem::path& path, const std::string& what);

}  // namespace ecosim
