#!/usr/bin/env bash
# CI: the quick campaign end to end with the real binary and SUMO: `eval --check` passes and
# writes its JUnit file, `report` builds every figure with all its points and the findings, and a
# partial campaign's report lists its missing cells.
#   quick_campaign_report.sh ECOSIM_BINARY SOURCE_DIR
set -euo pipefail
ecosim=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
campaign="$src/sumo_scenarios/highway3/quick-campaign.yaml"

"$ecosim" eval "$campaign" --workers 2 --out "$tmp/q.db" --check --junit "$tmp/j.xml" --quiet
grep -q 'failures="0"' "$tmp/j.xml"
"$ecosim" report "$tmp/q.db" --out "$tmp/report"
/usr/bin/python3 "$src/tests/eval/check_report.py" "$tmp/report" --complete
# Fig. 1.3 by default: NAME.train.db beside each policy file, all four shipped trainings.
for label in level-1 level-2 "AV w/ e" "AV w/o e"; do
  grep -q "^| $label | [0-9]* | 50000 | " "$tmp/report/report.md" ||
    { echo "report: Fig. 1.3 has no curve of $label from policies/*.train.db" >&2; exit 1; }
done
# --training given twice: exactly the curves of those two databases.
"$ecosim" report "$tmp/q.db" --out "$tmp/two" --training "$src/policies/level1.train.db" \
  --training "$src/policies/av_with_e.train.db"
rows=$(grep -cE "^\| (level-1|level-2|AV w/ e|AV w/o e) \| [0-9]+ \| 50000 \| " "$tmp/two/report.md")
if [ "$rows" != 2 ] || ! grep -q "^| AV w/ e | [0-9]* | 50000 | " "$tmp/two/report.md"; then
  echo "report --training twice: expected the curves of level-1 and AV w/ e only, got $rows" >&2
  exit 1
fi

# Issue 19: --training naming a missing file or one that is not SQLite exits 2 with a message
# (it was silently ignored, and a traceback).
echo "not a database" > "$tmp/notdb.txt"
for bad in "$tmp/notdb.txt" "$tmp/missing.db"; do
  set +e
  err=$("$ecosim" report "$tmp/q.db" --out "$tmp/bad" --training "$bad" 2>&1 >/dev/null)
  code=$?
  set -e
  if [ "$code" != 2 ] || ! grep -q -- "$bad: --training: " <<<"$err"; then
    echo "report --training $bad: expected exit 2 naming the file, got $code: $err" >&2
    exit 1
  fi
done

# Half of every cell (shard 0 of 2): the report says which cells are missing episodes.
"$ecosim" eval "$campaign" --shard 0/2 --out "$tmp/half.db" --quiet
"$ecosim" report "$tmp/half.db" --out "$tmp/half"
/usr/bin/python3 "$src/tests/eval/check_report.py" "$tmp/half" --missing 48
echo "quick campaign and report: ok"
