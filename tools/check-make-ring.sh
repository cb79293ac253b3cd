#!/usr/bin/env bash
# Checks tools/make_ring.py (rings of other circumferences for tools/calibrate-ring.sh and
# tools/world-sensitivity.sh): its 2100 m ring has exactly the junctions, edges and lanes (ids,
# lengths, shapes) of the shipped sumo_scenarios/highway3/ring.net.xml (the calibrated
# circumference, docs/world.md), and its 1000 m ring's middle lanes are 250 m long.
#   tools/check-make-ring.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
geometry() { grep -E '<(junction|edge|lane) ' "$1"; }
/usr/bin/python3 "$root/tools/make_ring.py" 2100 "$tmp/r2100" > /dev/null
if ! diff <(geometry "$root/sumo_scenarios/highway3/ring.net.xml") <(geometry "$tmp/r2100/ring.net.xml") > "$tmp/diff"; then
  echo "check-make-ring: the 2100 m ring of tools/make_ring.py differs from the shipped network:" >&2
  head -n 20 "$tmp/diff" | cut -c1-200 >&2
  exit 1
fi
/usr/bin/python3 "$root/tools/make_ring.py" 1000 "$tmp/r1000" > /dev/null
lengths=$(grep -oE '<lane id="e[0-3]_1" [^>]*length="[0-9.]+"' "$tmp/r1000/ring.net.xml" | grep -oE 'length="[0-9.]+"' | sort -u)
if [ "$lengths" != 'length="250.00"' ]; then
  echo "check-make-ring: the 1000 m ring's middle lanes are not 250 m long: $lengths" >&2
  exit 1
fi
echo "check-make-ring: make_ring.py's 2100 m ring is the shipped geometry; its 1000 m ring has 250 m quarters"
