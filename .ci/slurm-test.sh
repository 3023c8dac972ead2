#!/usr/bin/env bash
# Slurm, for real, on this one machine: starts munge and a single-node Slurm (slurmctld + slurmd in the
# foreground, in the background of this script, state in a temporary folder; no systemd, no cgroups, no
# accounting), then
#   1. submits a --shard auto array job of three tasks and a merge job that depends on it,
#   2. submits an MPI search (gaitsweep search --mpi through sbatch), started once by mpirun inside the
#      allocation and once by srun --mpi=pmix,
# checks that both give the results.csv of a single-process search of the same spec, and stops everything it
# started (also on failure). Needs Debian's slurm-wlm, munge, openmpi-bin (all in .ci/install-deps.sh).
#   bash .ci/slurm-test.sh [path/to/gaitsweep]
set -euo pipefail
cd "$(dirname "$0")/.."
gs="$(realpath "${1:-build/gaitsweep}")"
tmp="$(mktemp -d /tmp/gaitsweep-slurm.XXXXXX)"
chmod 755 "$tmp"  # munged insists that the folders above its socket are traversable
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
say() { echo "slurm-test: $*"; }

# munge, with its own socket and state (the key comes with Debian's package).
mkdir -p "$tmp/munge"
munged --foreground --force --socket="$tmp/munge/socket" --pid-file="$tmp/munge/pid" \
  --log-file="$tmp/munge/log" --seed-file="$tmp/munge/seed" >"$tmp/munge/out" 2>&1 &
pids+=($!)

cpus="$(nproc)"
port=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/jobs"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=gaitsweep
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
NodeName=gsnode NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=gsnode Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:4
CONF
export SLURM_CONF="$tmp/slurm.conf"
for i in $(seq 50); do [ -S "$tmp/munge/socket" ] && break; sleep 0.1; done
slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N gsnode -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
for i in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 0.2
done
sinfo -h -o %T | grep -qE '^(idle|mixed|allocated)' || { cat "$tmp/slurmctld.log" "$tmp/slurmd.log" >&2; say "the node did not come up"; exit 1; }
say "single-node Slurm up ($cpus CPUs, port $port)"

cat >"$tmp/spec.json" <<'SPEC'
{"base": {"duration": 0.5, "stop_on_fall": true}, "gaits": ["trot", "pace"], "replicates": 2,
 "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}, {"name": "h", "values": [0.25, 0.27]}]}
SPEC
"$gs" search --quiet --spec "$tmp/spec.json" --out "$tmp/single"

# 1. An array job of three shards (--shard auto reads SLURM_ARRAY_TASK_ID / _COUNT), then the merge after it
#    (afterany: a shard with failed runs exits 1 yet is complete; the merge refuses incomplete shards itself).
#    A shard runs the search alone; the search on the merged folder finds every run and adds the validation.
array=$(sbatch --parsable --array=0-2 -c 1 -o "$tmp/jobs/shard-%a.out" --wrap \
  "'$gs' search --quiet --threads 1 --spec '$tmp/spec.json' --shard auto --out $tmp/shard-\$SLURM_ARRAY_TASK_ID")
merge=$(sbatch --parsable --dependency=afterany:"$array" -c 1 -o "$tmp/jobs/merge.out" --wrap \
  "'$gs' merge --quiet '$tmp/shard-0' '$tmp/shard-1' '$tmp/shard-2' --out '$tmp/merged' && '$gs' search --quiet --threads 1 --spec '$tmp/spec.json' --out '$tmp/merged'")
# 2. An MPI search: rank 0 logs, the other ranks run (mpirun takes the allocation from Slurm).
mpi=$(sbatch --parsable -n 3 --overcommit -o "$tmp/jobs/mpi.out" --wrap \
  "mpirun --allow-run-as-root --oversubscribe --bind-to none --mca pml ob1 --mca btl self,vader '$gs' search --quiet --mpi --threads 1 --spec '$tmp/spec.json' --out '$tmp/mpi'")
# 3. The same MPI search started by Slurm itself: srun with PMIx (Debian's slurm-wlm ships mpi_pmix).
srun_mpi=$(sbatch --parsable -n 3 --overcommit -o "$tmp/jobs/srun.out" --wrap \
  "srun --mpi=pmix '$gs' search --quiet --mpi --threads 1 --spec '$tmp/spec.json' --out '$tmp/srun'")
say "submitted array $array, merge $merge (afterany), MPI search $mpi (mpirun), $srun_mpi (srun --mpi=pmix)"

for i in $(seq 900); do  # at most 3 minutes
  [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
  sleep 0.2
done
status() { scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1; }
for j in "$merge" "$mpi" "$srun_mpi"; do
  if [ "$(status "$j")" != "JobState=COMPLETED" ]; then
    say "job $j: $(status "$j") $(scontrol show job "$j" | grep -o 'Reason=[^ ]*')"
    tail -n 20 "$tmp"/jobs/*.out >&2 || true
    exit 1
  fi
done
cmp "$tmp/single/results.csv" "$tmp/merged/results.csv"
cmp "$tmp/single/results.jsonl" "$tmp/merged/results.jsonl"
cmp "$tmp/single/results.jsonl" "$tmp/mpi/results.jsonl"
cmp "$tmp/single/results.jsonl" "$tmp/srun/results.jsonl"
say "the merged array job and both MPI searches equal the single-process search ($(($(wc -l <"$tmp/single/results.jsonl"))) runs)"
