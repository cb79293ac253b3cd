#!/usr/bin/env bash
# Sets everything up and runs the whole test suite: the style check, the release build's tests,
# then the same tests under AddressSanitizer + UndefinedBehaviorSanitizer, then 30 s of libFuzzer
# on every input reader (docs/fuzzing.md).
#   tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh release
tools/check-format.sh
ctest --preset release -j "$(nproc)"

tools/setup.sh asan
ctest --preset asan -j "$(nproc)"

tools/fuzz.sh 30
echo "test: all checks passed"
