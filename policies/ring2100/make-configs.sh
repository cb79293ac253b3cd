#!/usr/bin/env bash
# The configurations of issue 30's retraining on the adjusted 2100-m ring (docs/world.md, "Issue 30"): each a copy of issue 18's
# (policies/world18/) with the outputs in ring2100/, trained in the world with the traction limit
# (kinematics.powertrain_limit all, the default). Level-2 trains against the chosen level-1, the AV
# policies against the chosen level-1 and level-2, so the later levels are written once the earlier
# are chosen:
#   policies/ring2100/make-configs.sh level1
#   policies/ring2100/make-configs.sh level2 LEVEL1.policy
#   policies/ring2100/make-configs.sh av LEVEL1.policy LEVEL2.policy
# (the policy files by their names in policies/ring2100/).
set -euo pipefail
cd "$(dirname "$0")"
what="${1:?level1, level2 or av}"
rewrite() {  # FILE [SED-EXPRESSION...]
  local f=$1
  shift
  sed -e 's#policies/world18/#policies/ring2100/#' -e 's/(issue 18, part 4:/(issue 30, part 4, the 2100-m ring:/' "$@" \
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
