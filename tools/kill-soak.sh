#!/usr/bin/env bash
# Soak test of kill -9 and resume, for manual use: tests/reliability/kill_resume.py with many kills
# of `ecosim run` (--workers 1 and 2) and `ecosim train`, each rerun compared with an uninterrupted
# run (CTest reliability_kill_resume runs the same with 2 kills per command kind).
#   tools/kill-soak.sh [KILLS]      KILLS per command kind, default 50
# Environment: ECOSIM (default build/release/ecosim), SEED (default: a new one, printed).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
kills="${1:-50}"
seed="${SEED:-$(( $(date +%s) % 100000 ))}"
echo "kill-soak: $kills kills per command kind, seed $seed (SEED=$seed $0 $kills repeats it)"
export ECOSIM_DATA_DIR="${ECOSIM_DATA_DIR:-$root/data}" SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
exec /usr/bin/python3 "$root/tests/reliability/kill_resume.py" \
  --ecosim "${ECOSIM:-$root/build/release/ecosim}" --kills "$kills" --seed "$seed"
