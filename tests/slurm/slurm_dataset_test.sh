#!/usr/bin/env bash
# A real single-node Slurm cluster runs `palpebra dataset` as a job array
# (deploy/slurm/dataset.sbatch), issue 22 item 4. Contract:
#   - a 4-task array (one shard per task) gives exactly the files of a
#     one-process run, byte for byte;
#   - a task killed mid-way (scancel --signal=KILL while its shard is half
#     written) and submitted again completes its shard: byte for byte the
#     same shard made in one go, and `palpebra dataset --verify` finds its
#     samples complete (and none damaged).
# It starts munged (its own key and socket), slurmctld and slurmd (127.0.0.1,
# a generated slurm.conf: ProctrackType=proctrack/linuxproc, TaskPlugin=
# task/none, no systemd or cgroups), all state in a temporary folder, and
# stops the daemons it started. Without Slurm it skips (exit 77), saying why;
# with PALPEBRA_REQUIRE_SLURM=1 (scripts/test.sh, CI) a missing Slurm fails.
#   slurm_dataset_test.sh PALPEBRA_EXECUTABLE SBATCH_SCRIPT
set -euo pipefail
palpebra=$(readlink -f "$1")
script=$(readlink -f "$2")

missing=()
for tool in munged munge slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$tool" >/dev/null 2>&1 || [ -x "/usr/sbin/$tool" ] || missing+=("$tool")
done
if [ ${#missing[@]} -gt 0 ]; then
  why="Slurm is not installed (missing: ${missing[*]}; Debian packages slurm-wlm and munge, scripts/install-deps.sh test)"
  if [ "${PALPEBRA_REQUIRE_SLURM:-0}" = 1 ]; then echo "FAIL: $why" >&2; exit 1; fi
  echo "SKIP: $why"
  exit 77
fi
if [ "$(id -u)" -ne 0 ]; then
  why="the single-node cluster runs its daemons as root (slurmd starts jobs as their user); run as root"
  if [ "${PALPEBRA_REQUIRE_SLURM:-0}" = 1 ]; then echo "FAIL: $why" >&2; exit 1; fi
  echo "SKIP: $why"
  exit 77
fi
export PATH=$PATH:/usr/sbin
start_s=$SECONDS
# Waits for job $1 (all its array tasks) to leave the queue.
wait_job() {
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.1
  done
  echo "FAIL: job $1 did not finish in 120 s" >&2
  return 1
}

T=$(mktemp -d /tmp/palpebra-slurm.XXXXXX)
chmod 755 "$T"
pids=()
cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  if [ $rc -ne 0 ]; then
    echo "--- logs ($T) ---" >&2
    tail -n 30 "$T"/log/* >&2 2>/dev/null || true
  fi
  rm -rf "$T"
  exit $rc
}
trap cleanup EXIT
mkdir -p "$T/munge" "$T/state" "$T/spool" "$T/log" "$T/out"
chmod 711 "$T/munge"

# munged with its own key and socket.
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
munged -F -f --socket="$T/munge/sock" --key-file="$T/munge/munge.key" --pid-file="$T/munge/pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/munge/seed" >"$T/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$T/munge/sock" ] && break; sleep 0.1; done
munge -n -S "$T/munge/sock" | unmunge -S "$T/munge/sock" >/dev/null

# Two free ports, from the kernel's ephemeral range.
pick_port() {
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then echo "$p"; return; fi
  done
  return 1
}
ctld_port=$(pick_port)
slurmd_port=$(pick_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(pick_port); done
cpus=$(nproc)
cat >"$T/slurm.conf" <<CONF
ClusterName=palpebra-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SlurmdTimeout=30
MaxArraySize=1001
NodeName=palpebra-node NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$T/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" >"$T/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N palpebra-node -f "$SLURM_CONF" >"$T/log/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 150); do
  state=$(sinfo -h -n palpebra-node -o %T 2>/dev/null || true)
  case "$state" in idle*|mixed*|allocated*) up=1; break ;; esac
  sleep 0.2
done
[ $up = 1 ] || { echo "FAIL: the node did not come up (state '$state')" >&2; exit 1; }
echo "cluster up ($((SECONDS - start_s)) s)"

args=(--head builtin --count 12 --size 160x96 --camera left-eye --seed 21)
"$palpebra" dataset "${args[@]}" --out "$T/reference" 2>"$T/log/reference.err"

# 1. A 4-task array, one shard per task: the union is the one-process run.
job=$(sbatch --parsable --array=0-3 --output="$T/log/array-%A_%a.out" --chdir="$T" \
  --export=ALL,PALPEBRA="$palpebra" "$script" "${args[@]}" --out "$T/out/array")
wait_job "$job"
diff -r "$T/reference" "$T/out/array"
echo "array of 4: byte for byte the one-process run ($((SECONDS - start_s)) s)"

# 2. Kill one task mid-way and run it again: shard 1 of 4 of a set of clips
# (1.5 s at 10 fps each, 16 frames, so a clip takes long enough to be caught between its
# first record and its shard's last), against the same shard made in one go.
slow=(--head builtin --count 16 --size 64x48 --camera left-eye --sequence 1.5 --fps 10 --seed 22)
"$palpebra" dataset "${slow[@]}" --shard 1/4 --out "$T/slow-reference" 2>"$T/log/slow-reference.err"
job=$(sbatch --parsable --array=1 --output="$T/log/kill-%A_%a.out" --chdir="$T" \
  --export=ALL,PALPEBRA="$palpebra",DATASET_SHARDS=4 "$script" "${slow[@]}" --out "$T/out/kill")
for _ in $(seq 600); do [ -e "$T/out/kill/samples/00000001.json" ] && break; sleep 0.02; done
scancel --signal=KILL --full "$job"
wait_job "$job"
done_before=0
for i in 00000001 00000005 00000009 00000013; do [ -e "$T/out/kill/samples/$i.json" ] && done_before=$((done_before + 1)); done
echo "($((SECONDS - start_s)) s) task killed with $done_before of 4 samples of its shard complete"
[ "$done_before" -ge 1 ] && [ "$done_before" -lt 4 ] || { echo "FAIL: the kill did not land mid-way ($done_before of 4)" >&2; exit 1; }
if "$palpebra" dataset --verify "$T/out/kill" >"$T/log/verify-killed.out"; then
  echo "FAIL: --verify passed a half-made shard" >&2; exit 1
fi
job=$(sbatch --parsable --array=1 --output="$T/log/rerun-%A_%a.out" --chdir="$T" \
  --export=ALL,PALPEBRA="$palpebra",DATASET_SHARDS=4 "$script" "${slow[@]}" --out "$T/out/kill")
wait_job "$job"
grep -h "already complete" "$T"/log/rerun-*.out
diff -r "$T/slow-reference" "$T/out/kill"
# --verify: shard 1's four samples complete, the other shards' twelve not made here.
"$palpebra" dataset --verify "$T/out/kill" >"$T/log/verify-rerun.out" || true
grep -q "^4 complete, 12 missing, 0 damaged$" "$T/log/verify-rerun.out"
echo "($((SECONDS - start_s)) s) killed task re-run: byte for byte the same shard made in one go; --verify: 4 complete, 0 damaged"
