#!/usr/bin/env bash
# Ships the chosen run of a retraining as the project's policy (docs/world.md; docs/training.md,
# "Shipped policies"):
#   tools/ship-policy.sh DIR NAME STEM
# copies policies/DIR/STEM.policy, .log and .db (the learning curves) to policies/NAME.policy,
# NAME.train.log and NAME.train.db, and writes policies/NAME.train.yaml: STEM's configuration with
# the paths of policies/ and the shipped level-1 and level-2 in place of the runs of DIR it names
# (ship the level-k first: they must be byte-identical to the runs trained against), so that
# `ecosim train policies/NAME.train.yaml` trains the same policy again.
set -euo pipefail
cd "$(dirname "$0")/../policies"
dir="${1:?the directory of the retraining under policies/, e.g. ring2100}"
name="${2:?level1, level2, av_with_e or av_without_e}"
stem="${3:?the chosen run, e.g. level1-E0-seed101}"
case "$name" in level1 | level2 | av_with_e | av_without_e) ;; *)
  echo "ship-policy: NAME: expected level1, level2, av_with_e or av_without_e, found '$name'" >&2
  exit 2 ;;
esac
for f in "$stem.policy" "$stem.log" "$stem.db" "$stem.train.yaml"; do
  [ -f "$dir/$f" ] || { echo "ship-policy: policies/$dir/$f: no such file" >&2; exit 2; }
done
# The level-k runs this configuration trained against must be the shipped ones, byte for byte.
for level in level1 level2; do
  ref=$(sed -nE "s/.*$level: ($level-[ES][0-9]-seed[0-9]+\.policy).*/\1/p" "$dir/$stem.train.yaml")
  if [ -n "$ref" ] && [ "$level" != "$name" ] && ! cmp -s "$dir/$ref" "$level.policy"; then
    echo "ship-policy: policies/$dir/$ref differs from policies/$level.policy: ship $level first" >&2
    exit 2
  fi
done
setting=$(echo "$stem" | sed -E 's/.*-([ES][0-9])-seed([0-9]+)$/\1/')
seed=$(echo "$stem" | sed -E 's/.*-seed([0-9]+)$/\1/')
sqlite3 "$dir/$stem.db" "PRAGMA wal_checkpoint(TRUNCATE);" > /dev/null
cp "$dir/$stem.policy" "$name.policy"
cp "$dir/$stem.log" "$name.train.log"
cp "$dir/$stem.db" "$name.train.db"
sed -E -e 's#\.\./\.\./#../#g' \
    -e 's#(level[12])-[ES][0-9]-seed[0-9]+\.policy#\1.policy#g' \
    -e "s#^  out: $stem\.db.*#  out: $name.train.db   \# learning curves (table training_blocks)#" \
    -e "s#^  policy: .*#  policy: $name.policy#" \
    -e "s#^\#   build/release/ecosim train policies/$dir/$stem\.train\.yaml.*#\#   build/release/ecosim train policies/$name.train.yaml\n\# Setting $setting, seed $seed, chosen by the frozen-policy reward among two settings x two\n\# seeds (docs/world.md). The run itself is policies/$dir/$stem.train.yaml: the same\n\# configuration, on byte-identical inputs.#" \
    "$dir/$stem.train.yaml" > "$name.train.yaml"
echo "ship-policy: policies/$name.{policy,train.yaml,train.log,train.db} from policies/$dir/$stem"
