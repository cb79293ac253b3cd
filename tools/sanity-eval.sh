#!/usr/bin/env bash
# Sanity figures of the shipped policies: collision rate, lane changes and mean speed over 100
# episodes at n_c = 25 for each ego (level-0, level-1, level-2, AV w/ e, AV w/o e, FSM) against
# all-level-0 traffic and in the 15/55/30 mix. Results in results/sanity-eval.db; prints a table.
#   tools/sanity-eval.sh [ECOSIM_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
ecosim="${1:-build/release/ecosim}"
scenario=sumo_scenarios/highway3/scenario.sumocfg
egos=(level0 policies/level1.policy policies/level2.policy policies/av_with_e.policy
      policies/av_without_e.policy fsm)
for env in level0 mix; do
  for ego in "${egos[@]}"; do
    [ "$ego" = level0 ] || [ "$ego" = fsm ] || [ -f "$ego" ] || { echo "skipping $ego (not trained)"; continue; }
    "$ecosim" run "$scenario" --config "sumo_scenarios/highway3/eval-vs-$env.yaml" \
      --ego-policy "$ego" --workers 2 --quiet
  done
done
sqlite3 -header -column results/sanity-eval.db "
  SELECT CASE WHEN e.traffic LIKE 'mix 1/0/0%' THEN 'level-0' ELSE 'mix' END AS traffic,
         replace(replace(e.policy, rtrim(e.policy, replace(e.policy, '/', '')), ''), '.policy', '') AS ego,
         count(*) AS episodes,
         printf('%.1f %%', 100.0 * avg(e.collision_step IS NOT NULL)) AS collision_rate,
         printf('%.2f', avg(e.ego_lane_changes)) AS lane_changes,
         printf('%.2f', avg(e.mean_speed_mps)) AS speed_mps,
         printf('%.1f', avg(e.mpge)) AS mpge
  FROM episodes e GROUP BY e.run_id ORDER BY traffic DESC, e.run_id"
