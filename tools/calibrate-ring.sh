#!/usr/bin/env bash
# The world's calibration (issue 18, part 3): the ring's circumference is [chosen] (the paper gives
# no road length), set so that the untrained drivers move at the paper's speeds at n_c = 30. For
# each circumference, a ring made by tools/make_ring.py and one campaign of two cells at n_c = 30:
# the level-0 ego in all-level-0 traffic (target 20.5 +- 0.5 m/s) and the FSM in the 15/55/30 mix
# with the shipped level-1 and level-2 policies (target 24.5 +- 1 m/s, checked once they are
# retrained in the calibrated world). Neither driver is trained: these speeds measure the world.
#   tools/calibrate-ring.sh [EPISODES] [LENGTH_M...]
# EPISODES per cell (default 500); lengths default to 1500 1600 1700 1800 1900 2000. Outputs in OUT
# (default results/calibration/): rings, campaigns, databases; the table at the end, from the
# cell_metrics view (mean speed with its 95 % half-width). ECOSIM selects the binary (default
# build/release/ecosim); SEED the campaign seed (default 20261218); LEVEL1 and LEVEL2 the mix's
# level-1 and level-2 policy files (default the shipped policies/level1.policy and level2.policy).
set -euo pipefail
cd "$(dirname "$0")/.."
ecosim="${ECOSIM:-build/release/ecosim}"
episodes="${1:-500}"
[[ "$episodes" =~ ^[1-9][0-9]*$ ]] || { echo "calibrate-ring: EPISODES: expected a positive integer, found '$episodes'" >&2; exit 2; }
shift || true
lengths=("$@")
((${#lengths[@]})) || lengths=(1500 1600 1700 1800 1900 2000)
top=$(pwd)
out="${OUT:-$top/results/calibration}"
mkdir -p "$out" && out=$(cd "$out" && pwd)
seed="${SEED:-20261218}"
level1="$(realpath "${LEVEL1:-$top/policies/level1.policy}")"
level2="$(realpath "${LEVEL2:-$top/policies/level2.policy}")"
for length in "${lengths[@]}"; do
  [[ "$length" =~ ^[1-9][0-9]*$ ]] || { echo "calibrate-ring: LENGTH_M: expected whole metres, found '$length'" >&2; exit 2; }
  ring="$out/ring$length"
  [ -f "$ring/ring.net.xml" ] || /usr/bin/python3 tools/make_ring.py "$length" "$ring" > /dev/null
  cat > "$out/ring$length.yaml" <<YAML
name: calibration-ring$length
scenario: $ring/scenario.sumocfg
experiment: $top/sumo_scenarios/highway3/experiment.yaml
seed: $seed
episodes_per_cell: $episodes
episode_steps: 200
soc_start_pct: [15, 90]
cars: [30]
policies:
  level0: level0
  fsm: fsm
environments:
  level0:
    mix: {level0: 1, level1: 0, level2: 0}
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: $level1, level2: $level2}
cells:
  - {policies: [level0], environments: [level0]}
  - {policies: [fsm], environments: [mix]}
record:
  steps: none
  out: $out/ring$length.db
YAML
  "$ecosim" eval "$out/ring$length.yaml" --workers 2 --quiet
done
echo "| circumference (m) | episodes per cell | level-0 in all-level-0, m/s | FSM in the mix, m/s | FSM collision rate |"
echo "|---|---|---|---|---|"
for length in "${lengths[@]}"; do
  sqlite3 -separator '|' "$out/ring$length.db" \
    "SELECT (SELECT episodes FROM cell_metrics WHERE policy = 'level0'),
            (SELECT printf('%.2f +- %.2f', mean_speed_mps, mean_speed_half) FROM cell_metrics WHERE policy = 'level0'),
            (SELECT printf('%.2f +- %.2f', mean_speed_mps, mean_speed_half) FROM cell_metrics WHERE policy = 'fsm'),
            (SELECT printf('%.1f %%', collision_rate_pct) FROM cell_metrics WHERE policy = 'fsm')" |
    awk -F'|' -v l="$length" '{ printf "| %s | %s | %s | %s | %s |\n", l, $1, $2, $3, $4 }'
done
