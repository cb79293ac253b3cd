#!/usr/bin/env bash
# Fuzzes every input reader with libFuzzer (docs/fuzzing.md). Builds the fuzz preset, replays every
# kept crash input of tests/data/fuzz-regressions/<target>/ once, then runs each target for
# SECONDS on a copy of fuzz/corpus/<target>/ (the committed corpus does not grow), prints the
# executions per target and their total, and fails if any target crashed, hung, leaked or
# exhausted memory; such an input is copied into tests/data/fuzz-regressions/<target>/.
#   tools/fuzz.sh [SECONDS_PER_TARGET]   (default 30; CI runs tools/fuzz.sh 30 from tools/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-30}"
targets=(experiment_config training_config campaign vehicle_file csv_map drive_cycle policy_file
         checkpoint)
regressions=tests/data/fuzz-regressions
bin=build/fuzz/fuzz

build_start=$SECONDS
tools/setup.sh fuzz
build_time=$((SECONDS - build_start))

work="$(mktemp -d "${TMPDIR:-/tmp}/ecosim-fuzz.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# The targets write their scratch files under $TMPDIR (fuzz/feed/scratch_files.hpp).
export TMPDIR="$work/tmp"
mkdir -p "$TMPDIR"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0"
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
common=(-timeout=10 -rss_limit_mb=2048)

failed=()
run_start=$SECONDS

# 1. Every kept crash input must now be accepted or rejected with an InputError.
for t in "${targets[@]}"; do
  inputs=()
  if [ -d "$regressions/$t" ]; then
    while IFS= read -r -d '' f; do inputs+=("$f"); done \
      < <(find "$regressions/$t" -type f ! -name README.md -print0 | sort -z)
  fi
  ((${#inputs[@]})) || continue
  if "$bin/fuzz_$t" "${common[@]}" "${inputs[@]}" > "$work/$t.replay.log" 2>&1; then
    echo "fuzz: $t: ${#inputs[@]} regression inputs pass"
  else
    echo "fuzz: $t: a regression input of $regressions/$t fails again:"
    tail -40 "$work/$t.replay.log"
    failed+=("$t (regression)")
  fi
done

# 2. Fuzz each target for the given time.
total=0
printf '%-18s %12s  %s\n' target executions result
for t in "${targets[@]}"; do
  corpus="$work/corpus/$t"
  artifacts="$work/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  cp fuzz/corpus/"$t"/* "$corpus"/
  dict=()
  if [ -f "fuzz/dict/$t.dict" ]; then dict=(-dict="fuzz/dict/$t.dict"); fi
  result=ok
  if ! "$bin/fuzz_$t" "$corpus" "${common[@]}" "${dict[@]}" -max_total_time="$seconds" \
       -print_final_stats=1 -artifact_prefix="$artifacts/" > "$work/$t.log" 2>&1; then
    result=FAILED
    failed+=("$t")
  fi
  runs=$(awk '/^stat::number_of_executed_units:/ {n = $2} END {print n + 0}' "$work/$t.log")
  total=$((total + runs))
  printf '%-18s %12d  %s\n' "$t" "$runs" "$result"
  if [ "$result" != ok ]; then
    grep -E -A30 '^==[0-9]+==ERROR|runtime error|deadly signal|uncaught|ERROR: libFuzzer' \
      "$work/$t.log" | head -60 || tail -40 "$work/$t.log"
    mkdir -p "$regressions/$t"
    for a in "$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*; do
      [ -e "$a" ] || continue
      cp "$a" "$regressions/$t/"
      echo "fuzz: $t: kept $regressions/$t/$(basename "$a")"
    done
  fi
done
printf '%-18s %12d\n' total "$total"
echo "fuzz: build ${build_time} s, replay and fuzzing $((SECONDS - run_start)) s"

if ((${#failed[@]})); then
  echo "fuzz: FAILED: ${failed[*]} (inputs kept in $regressions/; docs/fuzzing.md)"
  exit 1
fi
echo "fuzz: no crashes"
