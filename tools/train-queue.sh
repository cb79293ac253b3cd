#!/usr/bin/env bash
# Runs `ecosim train` on each configuration given, keeping at most MAX (default 2) trainings of
# this machine running at once (those already running count), each logging to the .log beside its
# configuration (appended to, so an interrupted and resumed training keeps its whole record). For long studies in the background:
#   nohup tools/train-queue.sh CONFIG.train.yaml... &
set -euo pipefail
cd "$(dirname "$0")/.."
ecosim="${ECOSIM:-build/release/ecosim}"
max="${MAX:-2}"
for cfg in "$@"; do
  while (($(pgrep -fc "ecosim[^ ]* train" || true) >= max)); do sleep 15; done
  log="$(dirname "$cfg")/$(basename "$cfg" .train.yaml).log"
  echo "train-queue: $(date -u +%FT%TZ) starting $cfg"
  nohup "$ecosim" train "$cfg" >> "$log" 2>&1 &
  sleep 5
done
wait
echo "train-queue: $(date -u +%FT%TZ) all done"
