#!/usr/bin/env bash
# Checks that the committed sumo_scenarios/highway3/ring.net.xml is exactly what tools/make-network.sh
# generates from the plain-XML sources. Exit 0 if identical, else prints the head of the diff and exits 1.
#   tools/check-network.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
committed="$root/sumo_scenarios/highway3/ring.net.xml"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

"$root/tools/make-network.sh" "$tmp/ring.net.xml" >/dev/null
if [ ! -f "$committed" ]; then
  echo "check-network: $committed is missing (run tools/make-network.sh)" >&2
  exit 1
fi
if diff -u "$committed" "$tmp/ring.net.xml" >"$tmp/diff"; then
  echo "check-network: ring.net.xml matches its sources"
  exit 0
fi
echo "check-network: ring.net.xml differs from what tools/make-network.sh generates (first 40 lines of diff, long lines cut at 200 characters):" >&2
head -n 40 "$tmp/diff" | cut -c1-200 >&2
echo "check-network: run tools/make-network.sh to regenerate it" >&2
exit 1
