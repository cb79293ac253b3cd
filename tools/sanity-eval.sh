#!/usr/bin/env bash
# Sanity figures of the shipped policies: collision rate, lane changes and mean speed over 100
# episodes at n_c = 25 for each ego (level-0, level-1, level-2, AV w/ e, AV w/o e, FSM) against
# all-level-0 traffic and in the 15/55/30 mix. Prints a table with Wilson's 95 % interval of each
# collision rate.
#   tools/sanity-eval.sh [ECOSIM_BINARY] [POLICY_DIR] [EPISODES]
# POLICY_DIR (default policies) holds level1/level2/av_with_e/av_without_e.policy; its level-1 and
# level-2 policies also drive the mix's cars. EPISODES (default 100, as the configurations say)
# per ego and traffic; episode k is the same whatever EPISODES, so 1000 extends the 100. Results
# go to results/sanity-eval.db for the shipped policies and 100 episodes, else to
# results/sanity-eval-<name of POLICY_DIR>[-<EPISODES>].db.
set -euo pipefail
cd "$(dirname "$0")/.."
ecosim="${1:-build/release/ecosim}"
dir="${2:-policies}"
dir="${dir%/}"
episodes="${3:-100}"
[[ "$episodes" =~ ^[1-9][0-9]*$ ]] || { echo "sanity-eval: EPISODES: expected a positive integer, found '$episodes'" >&2; exit 2; }
[ -d "$dir" ] || { echo "sanity-eval: $dir: no such policy directory" >&2; exit 2; }
scenario=sumo_scenarios/highway3/scenario.sumocfg
configs=sumo_scenarios/highway3
out=results/sanity-eval.db
tmp=""
if [ "$dir" != policies ] || [ "$episodes" != 100 ]; then
  # The same evaluation configurations, with the mix's policies and the output redirected; paths
  # made absolute because a configuration's relative paths are read from its own folder.
  absdir=$(cd "$dir" && pwd)
  out="results/sanity-eval-$(basename "$absdir")$([ "$episodes" = 100 ] || echo "-$episodes").db"
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  top=$(pwd)
  for env in level0 mix; do
    sed -e "s#\.\./\.\./policies/#$absdir/#g" -e "s#\.\./\.\./results/sanity-eval.db#$top/$out#" \
        -e "s#\.\./\.\./#$top/#g" "$configs/eval-vs-$env.yaml" > "$tmp/eval-vs-$env.yaml"
  done
  configs="$tmp"
fi
mkdir -p results
egos=(level0 "$dir/level1.policy" "$dir/level2.policy" "$dir/av_with_e.policy"
      "$dir/av_without_e.policy" fsm)
for env in level0 mix; do
  for ego in "${egos[@]}"; do
    [ "$ego" = level0 ] || [ "$ego" = fsm ] || [ -f "$ego" ] || { echo "skipping $ego (not trained)"; continue; }
    "$ecosim" run "$scenario" --config "$configs/eval-vs-$env.yaml" \
      --ego-policy "$ego" --episodes "$episodes" --workers 2 --quiet
  done
done
sqlite3 -header -column "$out" "
  SELECT CASE WHEN e.traffic LIKE 'mix 1/0/0%' THEN 'level-0' ELSE 'mix' END AS traffic,
         replace(replace(e.policy, rtrim(e.policy, replace(e.policy, '/', '')), ''), '.policy', '') AS ego,
         count(*) AS episodes,
         printf('%.1f %%', 100.0 * avg(e.collision_step IS NOT NULL)) AS collision_rate,
         printf('[%.1f, %.1f]', 100 * (w.centre - w.half), 100 * (w.centre + w.half)) AS wilson95,
         printf('%.2f', avg(e.ego_lane_changes)) AS lane_changes,
         printf('%.2f', avg(e.mean_speed_mps)) AS speed_mps,
         printf('%.1f', avg(e.mpge)) AS mpge
  FROM episodes e JOIN (
    -- Wilson's 95 % interval of each run's ego collision rate (z = 1.96).
    SELECT run_id,
           (p + 1.9208 / n) / (1 + 3.8416 / n) AS centre,
           1.96 * sqrt(p * (1 - p) / n + 0.9604 / (n * n)) / (1 + 3.8416 / n) AS half
    FROM (SELECT run_id, avg(collision_step IS NOT NULL) AS p, count(*) * 1.0 AS n
          FROM episodes GROUP BY run_id)) w USING (run_id)
  GROUP BY e.run_id ORDER BY traffic DESC, e.run_id"
