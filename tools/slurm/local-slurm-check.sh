#!/usr/bin/env bash
# Sets up a one-node Slurm on this machine (munge, slurmctld, slurmd, a minimal slurm.conf in a
# temporary directory; run as root), submits the quick campaign as a job array of shards with its
# merge job (tools/slurm/submit-array.sh) and, if ecosim was built with Open MPI, as one MPI job
# (tools/slurm/submit-mpi.sh), waits, checks each database against a one-process run of the same
# campaign (the cell_metrics view and every episode row, run ids aside), and stops the daemons.
# Its output is recorded in docs/cluster.md.
#   tools/slurm/local-slurm-check.sh [EPISODES_PER_CELL (default 4)] [SHARDS (default 2)]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
episodes=${1:-4}
shards=${2:-2}
ecosim=${ECOSIM:-$top/build/release/ecosim}
campaign=$top/sumo_scenarios/highway3/quick-campaign.yaml
# Exit 77: cannot run here (CTest reports it as skipped).
[ "$(id -u)" = 0 ] || { echo "local-slurm-check: skipped: needs root (it starts munged, slurmctld, slurmd)" >&2; exit 77; }
for c in munged slurmctld slurmd sbatch sqlite3; do
  command -v "$c" > /dev/null || { echo "local-slurm-check: skipped: $c missing (apt install slurm-wlm munge sqlite3)" >&2; exit 77; }
done
[ -x "$ecosim" ] || { echo "local-slurm-check: build first (tools/setup.sh)" >&2; exit 2; }

d=$(mktemp -d /tmp/ecosim-slurm.XXXXXX)
host=$(hostname -s)
# Slurm's ports must be free (another Slurm on this machine would answer instead).
if (exec 3<> /dev/tcp/127.0.0.1/6817) 2> /dev/null; then
  echo "local-slurm-check: skipped: port 6817 is in use (a Slurm controller runs here already)" >&2
  exit 77
fi
cleanup() {
  [ -f "$d/slurmd.pid" ] && kill "$(cat "$d/slurmd.pid")" 2> /dev/null || true
  [ -f "$d/slurmctld.pid" ] && kill "$(cat "$d/slurmctld.pid")" 2> /dev/null || true
  [ -f "$d/munged.pid" ] && kill "$(cat "$d/munged.pid")" 2> /dev/null || true
  sleep 1
  rm -rf "$d"
}
trap cleanup EXIT
mkdir -p "$d"/{state,spool,munge,run,jobs}
chmod 700 "$d/munge"
dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$d/munge/munge.key"
munged --force --key-file="$d/munge/munge.key" --socket="$d/run/munge.socket" \
  --pid-file="$d/munged.pid" --log-file="$d/munged.log" --seed-file="$d/munge/seed"
cat > "$d/slurm.conf" << CONF
ClusterName=ecosim-local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/run/munge.socket
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) RealMemory=$(($(free -m | awk '/^Mem:/{print $2}') * 9 / 10)) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$d/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  sinfo -h -o %T 2> /dev/null | grep -q idle && break
  sleep 1
done
echo "one-node Slurm on $host: $(sinfo -h -o '%P %D node(s) %c CPUs %T')"

start=$(date +%s)
out=$d/jobs
ids=$(OUT_DIR=$out SHARDS=$shards CPUS_PER_TASK=1 TIME=00:30:00 ECOSIM=$ecosim \
  "$top/tools/slurm/submit-array.sh" "$campaign" --episodes-per-cell "$episodes" --quiet)
echo "$ids"
merge_job=$(echo "$ids" | sed -n 's/.*merge job \([0-9]*\).*/\1/p')
mpi=no
if ldd "$ecosim" | grep -q libmpi; then
  mpi=yes
  OUT=$out/mpi.db NTASKS=$(nproc) TIME=00:30:00 ECOSIM=$ecosim \
    "$top/tools/slurm/submit-mpi.sh" "$campaign" --episodes-per-cell "$episodes" --quiet
fi
for _ in $(seq 600); do
  [ -z "$(squeue -h 2> /dev/null)" ] && break
  sleep 1
done
echo "jobs finished after $(($(date +%s) - start)) s"
cat "$out"/ecosim-*.out
[ -f "$out/merged.db" ] || { echo "local-slurm-check: FAIL: no merged database" >&2; tail -20 "$d"/*.log >&2; exit 1; }

"$ecosim" eval "$campaign" --episodes-per-cell "$episodes" --out "$d/one.db" --quiet
q_metrics="SELECT policy, environment, cars, episodes, ego_collisions, ego_collisions_filtered, lane_changes, mpge, mean_speed_mps FROM cell_metrics ORDER BY position"
q_episodes="SELECT c.policy, c.environment, c.cars, e.episode, e.steps, e.soc_start_pct, e.soc_end_pct, e.distance_m, e.energy_j, e.mpge, e.ego_lane_changes, e.collision_step FROM episodes e JOIN campaign_cells c ON c.run_id = e.run_id ORDER BY 1, 2, 3, 4"
dbs=("$out/merged.db")
[ "$mpi" = yes ] && dbs+=("$out/mpi.db")
for db in "${dbs[@]}"; do
  [ -f "$db" ] || { echo "local-slurm-check: FAIL: no $db" >&2; tail -20 "$d"/*.log >&2; exit 1; }
  for q in "$q_metrics" "$q_episodes"; do
    a=$(sqlite3 "$db" "$q" | sha256sum)
    b=$(sqlite3 "$d/one.db" "$q" | sha256sum)
    [ "$a" = "$b" ] || { echo "local-slurm-check: FAIL: $db differs from one process" >&2; exit 1; }
  done
done
n=$(sqlite3 "$out/merged.db" "SELECT count(*) FROM episodes")
echo "local-slurm-check: ok: job array of $shards shards + merge (job $merge_job) = one process ($n episodes, cell_metrics and every episode row identical)"
[ "$mpi" = yes ] && echo "local-slurm-check: ok: MPI job over $(nproc) ranks = one process"
exit 0
