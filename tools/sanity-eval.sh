#!/usr/bin/env bash
# Sanity figures of a set of policies: collision rate with its Wilson 95 % interval, lane changes,
# mean speed and MPGe per ego and traffic, from `ecosim eval` of a campaign file and its
# cell_metrics view (docs/evaluation.md, docs/results-schema.md); nothing is recomputed here.
#   tools/sanity-eval.sh [CAMPAIGN.yaml] [ECOSIM_BINARY] [EVAL_OPTION...]
# CAMPAIGN (default sumo_scenarios/highway3/sanity-campaign.yaml: the six egos level-0, level-1,
# level-2, AV w/ e, AV w/o e and FSM against all-level-0 traffic and in the 15/55/30 mix at
# n_c = 25, 100 episodes per cell, into results/sanity-eval.db). For another set of policies
# (a retrained policy directory), write a campaign file of its own: a copy of sanity-campaign.yaml
# whose `policies`, mix `policies` and `record.out` name that directory's files and database
# (paths are relative to the campaign file; policies/eps-0.2/sanity-campaign.yaml is one); nothing
# rewrites it here. EVAL_OPTIONs go to `ecosim eval`, e.g. `--episodes-per-cell 1000` (episode k
# of a cell is the same whatever the number, so 1000 extends the 100) or `--out DB` (not
# `--quiet`: the last line eval prints names the database and campaign read here). Paths are from
# the repository top.
# The cells' seeds come from the campaign seed and n_c (common random numbers: every ego meets
# the same starts), so the figures differ from those of the script before issue 21, which ran
# `ecosim run` with the seeds of eval-vs-level0.yaml (1000) and eval-vs-mix.yaml (2000).
set -euo pipefail
cd "$(dirname "$0")/.."
campaign="${1:-sumo_scenarios/highway3/sanity-campaign.yaml}"
ecosim="${2:-build/release/ecosim}"
shift $(($# < 2 ? $# : 2))
[ -f "$campaign" ] || { echo "sanity-eval: $campaign: no such campaign file" >&2; exit 2; }
# ecosim eval's last line names the database and the campaign: "results: DB (campaign N; ...)".
last=$("$ecosim" eval "$campaign" --workers 2 "$@" | tail -n 1)
[[ "$last" =~ ^results:\ (.*)\ \(campaign\ ([0-9]+)\; ]] ||
  { echo "sanity-eval: ecosim eval: expected 'results: DB (campaign N; ...)', found '$last'" >&2; exit 1; }
/usr/bin/python3 - "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}" <<'PY'
import sys
from tools.report import results_views  # run from the repository top (cd above)
rows = results_views.cell_metrics(results_views.connect(sys.argv[1]), int(sys.argv[2]))
envs = list(dict.fromkeys(r["environment"] for r in rows))  # in the campaign's order
print("| traffic | ego | n_c | episodes | collision rate | Wilson 95 % | lane changes / episode | "
      "mean speed m/s | MPGe |")
print("|---|---|---|---|---|---|---|---|---|")
for r in sorted(rows, key=lambda r: (envs.index(r["environment"]), r["position"])):
    mpge = "-" if r["mpge"] is None else f"{r['mpge']:.1f}"
    print(f"| {r['environment']} | {r['policy']} | {r['cars']} | {r['episodes']} | "
          f"{r['collision_rate_pct']:.1f} % | [{r['collision_rate_lo_pct']:.1f}, "
          f"{r['collision_rate_hi_pct']:.1f}] | {r['lane_changes']:.2f} | "
          f"{r['mean_speed_mps']:.2f} | {mpge} |")
PY
