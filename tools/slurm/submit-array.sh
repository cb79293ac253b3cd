#!/usr/bin/env bash
# Submits a campaign (or a run) as a Slurm job array of shards and a merge job that runs after
# every shard succeeded. The resources are the variables below; override any of them in the
# environment, e.g.
#   SHARDS=64 CPUS_PER_TASK=4 TIME=04:00:00 tools/slurm/submit-array.sh sumo_scenarios/highway3/paper-campaign.yaml
# Prints the two job ids. docs/cluster.md explains what is stored where and how to resume.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
input=${1:?usage: submit-array.sh CAMPAIGN.yaml|SCENARIO.sumocfg [extra ecosim options]}
shift
SHARDS=${SHARDS:-4}                         # array tasks = shards
CPUS_PER_TASK=${CPUS_PER_TASK:-2}           # --workers of each task
MEM_PER_CPU=${MEM_PER_CPU:-1G}              # ecosim run/eval stay under 100 MB per worker
TIME=${TIME:-02:00:00}                      # per task
PARTITION=${PARTITION:-}                    # empty: the cluster's default
ECOSIM=${ECOSIM:-$top/build/release/ecosim}
OUT_DIR=${OUT_DIR:-$PWD/ecosim-shards}      # on a file system every node sees
MERGED=${MERGED:-$OUT_DIR/merged.db}
COMMAND=${COMMAND:-eval}                    # eval (a campaign) or run (a scenario)
mkdir -p "$OUT_DIR"
part=()
[ -n "$PARTITION" ] && part=(--partition "$PARTITION")
export ECOSIM ECOSIM_INPUT="$(realpath "$input")" ECOSIM_SHARDS="$SHARDS" ECOSIM_OUT_DIR="$OUT_DIR" \
  ECOSIM_MERGED="$MERGED" ECOSIM_COMMAND="$COMMAND" ECOSIM_ARGS="$*"
array=$(sbatch --parsable --export=ALL "${part[@]}" --array="0-$((SHARDS - 1))" \
  --cpus-per-task="$CPUS_PER_TASK" --mem-per-cpu="$MEM_PER_CPU" --time="$TIME" \
  --chdir="$OUT_DIR" "$top/tools/slurm/array.sbatch")
merge=$(sbatch --parsable --export=ALL "${part[@]}" --dependency="afterok:$array" --cpus-per-task=1 \
  --mem-per-cpu="$MEM_PER_CPU" --time=01:00:00 --chdir="$OUT_DIR" "$top/tools/slurm/merge.sbatch")
echo "array job $array ($SHARDS shards), merge job $merge -> $MERGED"
