#!/usr/bin/env bash
# Sets everything up and runs the whole test suite: the style check, the release build's tests,
# then the same tests under AddressSanitizer + UndefinedBehaviorSanitizer.
#   tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh release
tools/check-format.sh
ctest --preset release -j "$(nproc)"

tools/setup.sh asan
ctest --preset asan -j "$(nproc)"
echo "test: all checks passed"
