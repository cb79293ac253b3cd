#!/usr/bin/env bash
# An `ecosim eval` campaign (or, with ECOSIM_COMMAND=run, an `ecosim run`) over the MPI ranks of
# one Slurm allocation: rank 0 owns the database, every task runs episodes. Submitted by
# tools/slurm/submit-mpi.sh, which sets the resources (tasks, nodes, time) and the variables below.
#SBATCH --job-name=ecosim-mpi
#SBATCH --output=%x-%j.out
set -euo pipefail
: "${ECOSIM:?path of the ecosim binary (built with Open MPI)}" "${ECOSIM_INPUT:?}" "${ECOSIM_OUT:?}"
command=${ECOSIM_COMMAND:-eval}
echo "ecosim $command over $SLURM_NTASKS MPI ranks on $SLURM_JOB_NODELIST -> $ECOSIM_OUT"
root=()
[ "$(id -u)" = 0 ] && root=(--allow-run-as-root)
# Open MPI takes the ranks and hosts from the Slurm allocation. Rerunning the same submission
# after a failure (a node lost, the time limit) runs only the missing episodes.
mpirun "${root[@]}" "$ECOSIM" "$command" "$ECOSIM_INPUT" --out "$ECOSIM_OUT" ${ECOSIM_ARGS:-}
