#!/usr/bin/env bash
# CI: `mpirun -np N ecosim eval|run` with real Open MPI (ranks on this machine, oversubscribed):
# the same tables as one process and as --workers 2, for N = 2 and 3; a rank killed with
# SIGKILL stops the job with mpirun's message naming the rank and host, and rerunning the same
# command finishes only the missing episodes, to the same tables.
#   mpi_equivalence.sh ECOSIM_BINARY SOURCE_DIR
set -euo pipefail
ecosim=$1
src=$2
compare=$src/tests/mpi/compare_results.py
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mpirun=(mpirun --oversubscribe)
[ "$(id -u)" = 0 ] && mpirun+=(--allow-run-as-root)
scenario=$src/sumo_scenarios/highway3/scenario.sumocfg

# `train` over MPI ranks is refused before it reads or writes anything (issue 34).
sed "s#\.\./#$src/#g" "$src/policies/level1.train.yaml" > "$tmp/t.train.yaml"
set +e
"${mpirun[@]}" -np 2 "$ecosim" train "$tmp/t.train.yaml" --episodes 2 > "$tmp/train.log" 2>&1
rc=$?
set -e
[ "$rc" -ne 0 ] && grep -q "ecosim train: expected one process, found an MPI job of 2 ranks" "$tmp/train.log" ||
  { cat "$tmp/train.log"; echo "mpi_equivalence: FAIL: train over MPI was not refused (rc $rc)"; exit 1; }
[ ! -e "$tmp/level1.train.db" ] && [ ! -e "$tmp/level1.policy" ] ||
  { echo "mpi_equivalence: FAIL: a refused train wrote files"; exit 1; }
cat > "$tmp/c.yaml" << EOF2
scenario: $scenario
seed: 11
episodes_per_cell: 5
episode_steps: 40
cars: [0, 8, 20]
policies: {av_with_e: $src/policies/av_with_e.policy, fsm: fsm, level1: $src/policies/level1.policy}
environments:
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: $src/policies/level1.policy, level2: $src/policies/level2.policy}
cells: [{policies: [av_with_e, fsm, level1], environments: [mix]}]
record: {steps: all}
EOF2

"$ecosim" eval "$tmp/c.yaml" --out "$tmp/one.db" --quiet
"$ecosim" eval "$tmp/c.yaml" --out "$tmp/w2.db" --workers 2 --quiet
/usr/bin/python3 "$compare" "$tmp/one.db" "$tmp/w2.db"
for n in 2 3; do
  "${mpirun[@]}" -np "$n" "$ecosim" eval "$tmp/c.yaml" --out "$tmp/np$n.db" --quiet
  /usr/bin/python3 "$compare" "$tmp/one.db" "$tmp/np$n.db"
done

run=(run "$scenario" --config "$src/tests/data/level0-experiment.yaml" --episodes 10
     --episode-steps 40 --ego-policy random)
"$ecosim" "${run[@]}" --out "$tmp/run1.db" --quiet
for n in 2 3; do
  "${mpirun[@]}" -np "$n" "$ecosim" "${run[@]}" --out "$tmp/run$n.db" --quiet
  /usr/bin/python3 "$compare" "$tmp/run1.db" "$tmp/run$n.db"
done

# Issue 19 B under MPI: a campaign whose densest cell does not fit on the ring (93 cars, 56 fit
# with 100-m gaps) is refused by rank 0 before any run row, and the other ranks do not hang.
sed -e "s|\.\./\.\./|$src/|g" -e 's/^  min_gap_m: 10 /  min_gap_m: 100 /' \
  "$src/sumo_scenarios/highway3/experiment.yaml" > "$tmp/wide.yaml"
cat > "$tmp/over.yaml" << EOF2
scenario: $scenario
experiment: $tmp/wide.yaml
episodes_per_cell: 2
episode_steps: 20
cars: [0, 93]
policies: {l0: level0}
environments: {e: {mix: {level0: 1, level1: 0, level2: 0}}}
cells: [{policies: [l0], environments: [e]}]
EOF2
set +e
timeout 120 "${mpirun[@]}" -np 2 "$ecosim" eval "$tmp/over.yaml" --out "$tmp/over.db" --quiet \
  > "$tmp/over.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || { cat "$tmp/over.log"; echo "mpi_equivalence: FAIL: over capacity exited $rc, not 2"; exit 1; }
grep -q "over.yaml: cars: expected at most 56 cars" "$tmp/over.log" ||
  { cat "$tmp/over.log"; echo "mpi_equivalence: FAIL: no capacity message"; exit 1; }
[ ! -e "$tmp/over.db" ] || { echo "mpi_equivalence: FAIL: over.db was written"; exit 1; }

# A killed rank: the job stops and names it; the rerun completes the campaign.
sed -i 's/episodes_per_cell: 5/episodes_per_cell: 60/; s/record: {steps: all}/record: {steps: none}/' "$tmp/c.yaml"
"$ecosim" eval "$tmp/c.yaml" --out "$tmp/big1.db" --workers 2 --quiet
set +e
"${mpirun[@]}" -np 3 "$ecosim" eval "$tmp/c.yaml" --out "$tmp/killed.db" --quiet > "$tmp/mpirun.log" 2>&1 &
job=$!
victim=""
for _ in $(seq 300); do
  for p in $(pgrep -x ecosim); do
    if tr '\0' ' ' < "/proc/$p/cmdline" 2> /dev/null | grep -q "killed.db" &&
       tr '\0' '\n' < "/proc/$p/environ" 2> /dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then
      victim=$p
    fi
  done
  if [ -n "$victim" ] && [ -f "$tmp/killed.db" ] &&
     [ "$(sqlite3 "$tmp/killed.db" "SELECT count(*) FROM episodes" 2> /dev/null || echo 0)" -ge 20 ]; then
    break
  fi
  sleep 0.1
done
[ -n "$victim" ] || { echo "mpi_equivalence: FAIL: no rank 1 found"; exit 1; }
kill -9 "$victim"
wait "$job"
rc=$?
set -e
cat "$tmp/mpirun.log"
[ "$rc" -ne 0 ] || { echo "mpi_equivalence: FAIL: the job went on after a rank was killed"; exit 1; }
grep -q "rank 1 .* on node $(hostname)" "$tmp/mpirun.log" ||
  { echo "mpi_equivalence: FAIL: mpirun did not name the killed rank and its host"; exit 1; }
[ "$(sqlite3 "$tmp/killed.db" "PRAGMA integrity_check")" = ok ]
stored=$(sqlite3 "$tmp/killed.db" "SELECT count(*) FROM episodes")
"${mpirun[@]}" -np 3 "$ecosim" eval "$tmp/c.yaml" --out "$tmp/killed.db" --quiet
/usr/bin/python3 "$compare" "$tmp/big1.db" "$tmp/killed.db"
echo "mpi_equivalence: ok (killed rank 1 with $stored of 540 episodes stored; the rerun completed them)"
