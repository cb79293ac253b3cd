#pragma once
#include <functional>

namespace ecosim::test {

// Runs `body` in a child process that cannot bypass file permissions: as root (CI containers)
// the child first drops to user and group 65534 (nobody). Returns the child's exit status, or
// -1 if it did not exit normally. File-permission tests need this because root may write to
// a file with mode 0444.
int run_unprivileged(const std::function<int()>& body);

}  // namespace ecosim::test
