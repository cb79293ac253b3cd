#!/usr/bin/env bash
# Sensitivity of the ego's collision rate to the [chosen] world values of the spec: the ring's
# circumference (500 m) and the observation's range thresholds (close < 20 m <= nominal < 40 m,
# range rate stable within +-0.5 m/s). docs/training.md, "Sensitivity to the world values".
#   tools/world-sensitivity.sh [POLICY] [EPISODES]
# A. Ring length, policy fixed: POLICY (default policies/level1.policy) and the level-0 ego against
#    all-level-0 traffic (sumo_scenarios/highway3/eval-vs-level0.yaml, its seed), EPISODES
#    (default 1000) each, on rings of 500, 750 and 1000 m made by tools/make_ring.py, at n_c = 25
#    and at the density of 25 cars on 500 m (37 and 50 cars).
# B. Thresholds, retrained: level-1 trained for TRAIN_EPISODES (default 10000) episodes with
#    policies/level1.train.yaml (seed 101, its learner settings, plus LEARNER if set, e.g.
#    LEARNER='{epsilon: 0.2}') under each threshold variant, then it and the level-0 ego evaluated
#    as in A in the same world. The shipped values are variant "base", trained the same way.
# Outputs in OUT (default results/world-sensitivity/): networks, configurations, policies, logs,
# databases; the table at the end. ECOSIM selects the binary (default build/release/ecosim); PARTS
# (default AB) which parts run; VARIANTS (default "base close10 close30 rate1.5") which variants of B.
set -euo pipefail
cd "$(dirname "$0")/.."
ecosim="${ECOSIM:-build/release/ecosim}"
policy="${1:-policies/level1.policy}"
episodes="${2:-1000}"
train_episodes="${TRAIN_EPISODES:-10000}"
[[ "$episodes" =~ ^[1-9][0-9]*$ ]] || { echo "world-sensitivity: EPISODES: expected a positive integer, found '$episodes'" >&2; exit 2; }
[[ "$train_episodes" =~ ^[1-9][0-9]*$ ]] || { echo "world-sensitivity: TRAIN_EPISODES: expected a positive integer, found '$train_episodes'" >&2; exit 2; }
[ -f "$policy" ] || { echo "world-sensitivity: $policy: no such policy file" >&2; exit 2; }
top=$(pwd)
out="${OUT:-$top/results/world-sensitivity}"
mkdir -p "$out" && out=$(cd "$out" && pwd)
eval_cfg="$top/sumo_scenarios/highway3/eval-vs-level0.yaml"

# evaluate NAME SUMOCFG CARS EGO [OBSERVATION_YAML]: one run into $out/NAME.db (idempotent: a
# finished run adds nothing when repeated). The evaluation configuration as it is, with the output
# and the observation set from the command line (--set), not a rewritten copy.
evaluate() {
  local name=$1 sumocfg=$2 cars=$3 ego=$4 obs=${5:-}
  local sets=()
  [ -z "$obs" ] || sets=(--set "observation=$obs")
  "$ecosim" run "$sumocfg" --config "$eval_cfg" --out "$out/$name.db" "${sets[@]}" \
    --ego-policy "$ego" --cars "$cars" --episodes "$episodes" --workers 2 --quiet
}

parts="${PARTS:-AB}"
# A. Ring length.
[[ "$parts" == *A* ]] && for length in 500 750 1000; do
  [ -f "$out/ring$length/ring.net.xml" ] || tools/make_ring.py "$length" "$out/ring$length" > /dev/null
done
[[ "$parts" == *A* ]] && for spec in 500:25 750:25 750:37 1000:25 1000:50; do
  length=${spec%:*} cars=${spec#*:}
  evaluate "A-ring$length-cars$cars-policy" "$out/ring$length/scenario.sumocfg" "$cars" "$top/$policy"
  evaluate "A-ring$length-cars$cars-level0" "$out/ring$length/scenario.sumocfg" "$cars" level0
done

# B. Range thresholds, each with its own level-1 training.
declare -A variants=(
  [base]="{close_m: 20, nominal_m: 40, rate_mps: 0.5}"
  [close10]="{close_m: 10, nominal_m: 30, rate_mps: 0.5}"
  [close30]="{close_m: 30, nominal_m: 60, rate_mps: 0.5}"
  [rate1.5]="{close_m: 20, nominal_m: 40, rate_mps: 1.5}"
)
[[ "$parts" == *B* ]] && for v in ${VARIANTS:-base close10 close30 rate1.5}; do
  [[ -n "${variants[$v]:-}" ]] || { echo "world-sensitivity: VARIANTS: unknown variant '$v' (known: ${!variants[*]})" >&2; exit 2; }
  obs=${variants[$v]}
  # The shipped configuration with its outputs, the observation and LEARNER set from the command
  # line; the policy file records the resolved configuration it was trained with.
  sets=(--set "record.out=$out/B-$v-training.db" --set "training.policy=$out/B-$v.policy"
        --set "observation=$obs")
  [ -z "${LEARNER:-}" ] || sets+=(--set "training.learner=$LEARNER")
  [ -f "$out/B-$v.policy" ] || "$ecosim" train policies/level1.train.yaml "${sets[@]}" \
    --episodes "$train_episodes" --quiet > "$out/B-$v.train.log" 2>&1
  sumocfg="$top/sumo_scenarios/highway3/scenario.sumocfg"
  evaluate "B-$v-policy" "$sumocfg" 25 "$out/B-$v.policy" "$obs"
  evaluate "B-$v-level0" "$sumocfg" 25 level0 "$obs"
done

# The table: ego collision rate with its Wilson 95 % interval, from the run_rewards view.
echo "| run | episodes | ego collisions | rate | Wilson 95 % | mean speed m/s | lane changes / episode |"
echo "|---|---|---|---|---|---|---|"
for db in "$out"/A-*.db "$out"/B-*-policy.db "$out"/B-*-level0.db; do
  [ -f "$db" ] || continue
  sqlite3 -separator ' | ' "$db" "SELECT '| $(basename "$db" .db)', episodes, ego_collisions,
      printf('%.1f %%', collision_rate_pct),
      printf('[%.1f, %.1f]', collision_rate_lo_pct, collision_rate_hi_pct),
      printf('%.2f', mean_speed_mps), printf('%.2f |', lane_changes) FROM run_rewards"
done
