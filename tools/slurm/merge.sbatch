#!/usr/bin/env bash
# After every task of the array: the shard databases merged into one (`ecosim merge`), which
# refuses shards of different commands and duplicates. Submitted by tools/slurm/submit-array.sh.
#SBATCH --job-name=ecosim-merge
#SBATCH --output=%x-%j.out
set -euo pipefail
: "${ECOSIM:?}" "${ECOSIM_SHARDS:?}" "${ECOSIM_OUT_DIR:?}" "${ECOSIM_MERGED:?merged database}"
shards=()
for ((i = 0; i < ECOSIM_SHARDS; i++)); do shards+=("$ECOSIM_OUT_DIR/shard-$i.db"); done
"$ECOSIM" merge "$ECOSIM_MERGED" "${shards[@]}"
