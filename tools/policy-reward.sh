#!/usr/bin/env bash
# The average reward per step of frozen policies in the traffic of a training configuration: the
# objective of Algorithm 1 measured like for like, for policies trained against different traffic
# (docs/training.md, "Shipping rule").
#   tools/policy-reward.sh TRAIN_YAML EPISODES POLICY...
# Each POLICY drives the ego of TRAIN_YAML's world (its traffic, its n_c range, its reward weights;
# `ecosim run --config` reads a training file as the experiment it holds and does not use its
# `training` section) for EPISODES episodes with --seed 7 (not a training seed) and --record none;
# every POLICY meets the same episodes (placements, speeds, SOC, traffic draws). Prints per POLICY
# the run_rewards view of the results (docs/results-schema.md): sum of R over all steps / number
# of steps, with its delta-method 95 % interval over episodes, and the ego collision rate.
# ECOSIM selects the binary (default build/release/ecosim).
set -euo pipefail
cd "$(dirname "$0")/.."
ecosim="${ECOSIM:-build/release/ecosim}"
(($# >= 3)) || { sed -n 5,12p "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
train=$1 episodes=$2
shift 2
[ -f "$train" ] || { echo "policy-reward: $train: no such training configuration" >&2; exit 2; }
[[ "$episodes" =~ ^[1-9][0-9]*$ ]] || { echo "policy-reward: EPISODES: expected a positive integer, found '$episodes'" >&2; exit 2; }
mkdir -p results/policy-reward
name=$(basename "$train" .train.yaml)
db="$(pwd)/results/policy-reward/$(basename "$(cd "$(dirname "$train")" && pwd)")-$name.db"
for policy in "$@"; do
  [ -f "$policy" ] || { echo "policy-reward: $policy: no such policy file" >&2; exit 2; }
  "$ecosim" run sumo_scenarios/highway3/scenario.sumocfg --config "$train" \
    --ego-policy "$(cd "$(dirname "$policy")" && pwd)/$(basename "$policy")" \
    --episodes "$episodes" --seed 7 --record none --out "$db" --workers 2 --quiet
done
# Every run in the database, as before (a rerun of a policy continues its run).
/usr/bin/python3 - "$db" <<'PY'
import os, sys
from tools.report import results_views  # run from the repository top (cd above)
con = results_views.connect(sys.argv[1])
print("| ego policy | episodes | mean R per step | 95 % interval | ego collision rate |")
print("|---|---|---|---|---|")
for r in results_views.run_rewards(con):
    half = float("nan") if r["reward_per_step_half"] is None else r["reward_per_step_half"]
    lo, hi = r["reward_per_step"] - half, r["reward_per_step"] + half
    print(f"| {os.path.relpath(r['policy'])} | {r['episodes']} | {r['reward_per_step']:.2f} | "
          f"[{lo:.2f}, {hi:.2f}] | {r['collision_rate_pct']:.1f} % |")
PY
