#!/usr/bin/env bash
# The average reward per step of frozen policies in the traffic of a training configuration: the
# objective of Algorithm 1 measured like for like, for policies trained against different traffic
# (docs/training.md, "Shipping rule").
#   tools/policy-reward.sh TRAIN_YAML EPISODES POLICY...
# Each POLICY drives the ego of TRAIN_YAML's world (its traffic, its n_c range, its reward weights;
# the `training` section dropped) for EPISODES episodes with seed 7 (not a training seed) and
# --record none; every POLICY meets the same episodes (placements, speeds, SOC, traffic draws).
# Prints per POLICY: sum of R over all steps / number of steps, with a delta-method 95 % interval
# over episodes, and the ego collision rate. ECOSIM selects the binary (default build/release/ecosim).
set -euo pipefail
cd "$(dirname "$0")/.."
ecosim="${ECOSIM:-build/release/ecosim}"
(($# >= 3)) || { sed -n 5,10p "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
train=$1 episodes=$2
shift 2
[ -f "$train" ] || { echo "policy-reward: $train: no such training configuration" >&2; exit 2; }
[[ "$episodes" =~ ^[1-9][0-9]*$ ]] || { echo "policy-reward: EPISODES: expected a positive integer, found '$episodes'" >&2; exit 2; }
top=$(pwd)
mkdir -p results/policy-reward
# The configuration beside the original, so that its relative paths (the traffic's policies) hold.
cfg="$(dirname "$train")/.policy-reward-$$.yaml"
trap 'rm -f "$cfg"' EXIT
name=$(basename "$train" .train.yaml)
db="$top/results/policy-reward/$(basename "$(cd "$(dirname "$train")" && pwd)")-$name.db"
sed -e '/^training:/,$d' -e 's/^seed: .*/seed: 7/' -e "s#^  out: .*#  out: $db#" \
    -e 's/^  steps: .*/  steps: none/' "$train" > "$cfg"
for policy in "$@"; do
  [ -f "$policy" ] || { echo "policy-reward: $policy: no such policy file" >&2; exit 2; }
  "$ecosim" run sumo_scenarios/highway3/scenario.sumocfg --config "$cfg" \
    --ego-policy "$(cd "$(dirname "$policy")" && pwd)/$(basename "$policy")" \
    --episodes "$episodes" --workers 2 --quiet
done
/usr/bin/python3 - "$db" <<'EOF'
import math, os, sqlite3, sys
con = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
print("| ego policy | episodes | mean R per step | 95 % interval | ego collision rate |")
print("|---|---|---|---|---|")
for run_id, policy in con.execute("SELECT DISTINCT run_id, policy FROM episodes ORDER BY run_id"):
    rows = con.execute("SELECT reward_r, steps, collision_step IS NOT NULL FROM episodes WHERE run_id = ?",
                       (run_id,)).fetchall()
    n = len(rows)
    r = sum(x[0] for x in rows) / sum(x[1] for x in rows)
    mean_t = sum(x[1] for x in rows) / n
    # Ratio estimator: var(r) ~ var(R_i - r T_i) / (n mean(T)^2).
    resid = [x[0] - r * x[1] for x in rows]
    var = sum(e * e for e in resid) / (n - 1) / (n * mean_t * mean_t) if n > 1 else float("nan")
    half = 1.959964 * math.sqrt(var)
    rate = 100.0 * sum(x[2] for x in rows) / n
    print(f"| {os.path.relpath(policy)} | {n} | {r:.2f} | [{r - half:.2f}, {r + half:.2f}] | {rate:.1f} % |")
EOF
