#!/usr/bin/env bash
# Ships the chosen run of each of issue 30's four retrainings as the project's policy
# (docs/world.md, "Issue 30"; docs/training.md, "Shipped policies"):
#   policies/world30/ship.sh NAME STEM
# copies world30/STEM.policy, .log and .db (the learning curves) to policies/NAME.policy,
# NAME.train.log and NAME.train.db, and writes policies/NAME.train.yaml: STEM's configuration with
# the paths of policies/ and the shipped level-1 and level-2 (byte-identical to the chosen runs
# it trained against), so `ecosim train policies/NAME.train.yaml` trains the same policy again.
set -euo pipefail
cd "$(dirname "$0")"
name="${1:?level1, level2, av_with_e or av_without_e}" stem="${2:?the chosen run, e.g. level1-E0-seed202}"
for f in "$stem.policy" "$stem.log" "$stem.db" "$stem.train.yaml"; do
  [ -f "$f" ] || { echo "ship: policies/world30/$f: no such file" >&2; exit 2; }
done
setting=$(echo "$stem" | sed -E 's/.*-(E0|S0)-seed([0-9]+)$/\1/') seed=$(echo "$stem" | sed -E 's/.*-seed([0-9]+)$/\1/')
sqlite3 "$stem.db" "PRAGMA wal_checkpoint(TRUNCATE);" > /dev/null
cp "$stem.policy" "../$name.policy"
cp "$stem.log" "../$name.train.log"
cp "$stem.db" "../$name.train.db"
sed -e 's#\.\./\.\./#../#g' \
    -e 's#level1-E0-seed202\.policy#level1.policy#; s#level2-E0-seed203\.policy#level2.policy#' \
    -e "s#^  out: $stem\.db.*#  out: $name.train.db   \# learning curves (table training_blocks)#" \
    -e "s#^  policy: $stem\.policy#  policy: $name.policy#" \
    -e "s#^\#   build/release/ecosim train policies/world30/$stem\.train\.yaml.*#\#   build/release/ecosim train policies/$name.train.yaml\n\# Issue 30, part 4: setting $setting, seed $seed, chosen by the frozen-policy reward among two\n\# settings x two seeds (docs/world.md, \"Issue 30\"). The run itself is\n\# policies/world30/$stem.train.yaml: the same configuration, on byte-identical inputs.#" \
    "$stem.train.yaml" > "../$name.train.yaml"
echo "ship: policies/$name.{policy,train.yaml,train.log,train.db} from policies/world30/$stem"
