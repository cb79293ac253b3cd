#!/usr/bin/env bash
# One task of a Slurm job array: shard $SLURM_ARRAY_TASK_ID of $ECOSIM_SHARDS of an `ecosim eval`
# campaign (or, with ECOSIM_COMMAND=run, of an `ecosim run`) into its own database. Submitted by
# tools/slurm/submit-array.sh, which sets the resources and the variables below.
#SBATCH --job-name=ecosim-shard
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
: "${ECOSIM:?path of the ecosim binary}" "${ECOSIM_INPUT:?campaign (eval) or scenario (run)}"
: "${ECOSIM_SHARDS:?number of shards}" "${ECOSIM_OUT_DIR:?directory of the shard databases}"
command=${ECOSIM_COMMAND:-eval}
workers=${SLURM_CPUS_PER_TASK:-1}
out="$ECOSIM_OUT_DIR/shard-$SLURM_ARRAY_TASK_ID.db"
echo "ecosim $command shard $SLURM_ARRAY_TASK_ID/$ECOSIM_SHARDS on $(hostname), $workers worker(s) -> $out"
# Rerunning a task (requeue, or the same submission again) continues its shard.
"$ECOSIM" "$command" "$ECOSIM_INPUT" --shard "$SLURM_ARRAY_TASK_ID/$ECOSIM_SHARDS" \
  --workers "$workers" --out "$out" ${ECOSIM_ARGS:-}
