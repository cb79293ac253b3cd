#!/usr/bin/env bash
# Submits a campaign (or a run) as one Slurm job over MPI ranks. The resources are the variables
# below; override any of them in the environment, e.g.
#   NTASKS=256 TIME=12:00:00 tools/slurm/submit-mpi.sh sumo_scenarios/highway3/paper-campaign.yaml
# Prints the job id. docs/cluster.md explains what is stored where and how to resume.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
input=${1:?usage: submit-mpi.sh CAMPAIGN.yaml|SCENARIO.sumocfg [extra ecosim options]}
shift
NTASKS=${NTASKS:-4}                     # MPI ranks (one core each)
NODES=${NODES:-}                        # empty: as Slurm places them
MEM_PER_CPU=${MEM_PER_CPU:-1G}
TIME=${TIME:-04:00:00}
PARTITION=${PARTITION:-}
ECOSIM=${ECOSIM:-$top/build/release/ecosim}
OUT=${OUT:-$PWD/ecosim-mpi.db}          # rank 0 writes it; the other ranks need not see it
COMMAND=${COMMAND:-eval}
extra=()
[ -n "$NODES" ] && extra+=(--nodes "$NODES")
[ -n "$PARTITION" ] && extra+=(--partition "$PARTITION")
export ECOSIM ECOSIM_INPUT="$(realpath "$input")" ECOSIM_OUT="$OUT" ECOSIM_COMMAND="$COMMAND" \
  ECOSIM_ARGS="$*"
job=$(sbatch --parsable --export=ALL "${extra[@]}" --ntasks="$NTASKS" --cpus-per-task=1 \
  --mem-per-cpu="$MEM_PER_CPU" --time="$TIME" --chdir="$(dirname "$OUT")" \
  "$top/tools/slurm/mpi.sbatch")
echo "MPI job $job ($NTASKS ranks) -> $OUT"
