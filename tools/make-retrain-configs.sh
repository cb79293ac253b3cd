#!/usr/bin/env bash
# The configurations of a retraining (docs/world.md, "Issue 30"): each a copy of issue 18's
# (policies/world18/) with its outputs in policies/DIR/ and TAG in its comment, trained in the
# shipped world. Level-2 trains against the chosen level-1, the AV policies against the chosen
# level-1 and level-2, so the later levels are written once the earlier are chosen:
#   tools/make-retrain-configs.sh DIR TAG level1
#   tools/make-retrain-configs.sh DIR TAG level2 LEVEL1.policy
#   tools/make-retrain-configs.sh DIR TAG av LEVEL1.policy LEVEL2.policy
# (the policy files by their names in policies/DIR/). policies/world30/make-configs.sh and
# policies/ring2100/make-configs.sh call it with their own DIR and TAG.
set -euo pipefail
dir="${1:?the output directory under policies/}" tag="${2:?the tag of the comment}"
shift 2
cd "$(dirname "$0")/../policies/$dir"
what="${1:?level1, level2 or av}"
rewrite() {  # FILE [SED-EXPRESSION...]
  local f=$1
  shift
  sed -e "s#policies/world18/#policies/$dir/#" -e "s/(issue 18, part 4:/($tag:/" "$@" \
    "../world18/$f" > "$f"
  echo "make-configs: $f"
}
case "$what" in
  level1)
    for f in $(cd ../world18 && ls level1-*.train.yaml); do rewrite "$f"; done ;;
  level2)
    l1="${2:?the chosen level-1 policy file}"
    for f in $(cd ../world18 && ls level2-*.train.yaml); do
      rewrite "$f" -e "s#level1: level1-E0-seed101.policy#level1: $l1#"
    done ;;
  av)
    l1="${2:?the chosen level-1 policy file}" l2="${3:?the chosen level-2 policy file}"
    for f in $(cd ../world18 && ls av_*.train.yaml); do
      rewrite "$f" -e "s#level1: level1-E0-seed101.policy#level1: $l1#" \
        -e "s#level2: level2-E0-seed203.policy#level2: $l2#"
    done ;;
  *) echo "make-configs: expected level1, level2 or av, found '$what'" >&2; exit 2 ;;
esac
