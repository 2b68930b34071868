#!/usr/bin/env bash
# Integration test of the installed testbed's Slurm scripts on a real,
# single-node Slurm: starts munged, slurmctld and slurmd on this machine
# (config, keys, state and logs in a temporary folder, ports chosen free),
# submits a study as a 4-task job array plus the dependent merge job
# (share/testbed/slurm/submit.sh) with one shard made to fail, checks that
# the merge says which shard did not finish, resubmits it (resubmit.sh),
# and compares the merged report.json, trials.csv and summary.csv with a
# one-process run byte for byte. Stops its daemons on every exit.
#
#   slurm_study_test.sh --install BUILD   installs BUILD into a temporary prefix first
#   slurm_study_test.sh --prefix P        the testbed installed in P (the package: /usr)
#
# Exit 0 pass, 1 fail, 77 skip (ctest SKIP_RETURN_CODE): only when Slurm or
# munge is not installed (scripts/install_deps.sh installs both).
set -euo pipefail
timeout_s=${SLURM_TEST_TIMEOUT_S:-600}
case "${1:-}" in
  --install | --prefix) [ $# -eq 2 ] || { echo "usage: $0 --install BUILD | --prefix P" >&2; exit 1; } ;;
  *) echo "usage: $0 --install BUILD | --prefix P" >&2; exit 1 ;;
esac

for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: '$tool' is not installed (scripts/install_deps.sh installs slurm-wlm and munge)"
    exit 77
  fi
done

tmp=$(mktemp -d /tmp/testbed_slurm.XXXXXX)
chmod 711 "$tmp"  # munged wants its socket's folder reachable by all
pids=()
cleanup() {
  local status=$?
  if [ -n "${SLURM_CONF:-}" ] && [ -f "${SLURM_CONF}" ]; then
    timeout 10 scontrol shutdown >/dev/null 2>&1 || true
  fi
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill "$pid" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ]; then
    for log in "$tmp"/*.log "$tmp"/study/logs/*.log; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 30 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT

if [ "$1" = "--install" ]; then
  prefix=$tmp/prefix
  cmake --install "$2" --prefix "$prefix" >/dev/null
else
  prefix=$(realpath "$2")
fi
testbed=$prefix/bin/testbed
share=$prefix/share/testbed
[ -x "$testbed" ] && [ -x "$share/slurm/submit.sh" ] ||
  { echo "FAIL: no installed testbed with its Slurm scripts in $prefix"; exit 1; }

# A TCP port nobody listens on (several of these tests may run at once).
free_port() {
  local port
  while true; do
    port=$((20000 + RANDOM % 30000))
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return; }
  done
}

# --- munge: its own key and socket
mungekey --create --keyfile="$tmp/munge.key" >/dev/null 2>&1 ||
  { dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none; }
chmod 600 "$tmp/munge.key"
munged --foreground --force --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge.seed" \
  2>"$tmp/munged.out" &
pids+=($!)
for _ in $(seq 100); do [ -S "$tmp/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge.socket" ] || { echo "FAIL: munged did not start"; exit 1; }

# --- slurm.conf for one node, this machine, as it describes itself
node=$(hostname -s)
hardware=$(slurmd -C | head -n 1 | sed -e 's/^NodeName=[^ ]* //' -e 's/ *UpTime=.*//')
user=$(id -un)
mkdir -p "$tmp/state" "$tmp/spool"
: >"$tmp/plugstack.conf"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=testbed$$
SlurmctldHost=${node}(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=${user}
SlurmdUser=${user}
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.socket
CredType=cred/munge
PlugStackConfig=$tmp/plugstack.conf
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
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=${node} NodeAddr=127.0.0.1 ${hardware} State=UNKNOWN
PartitionName=testbed Nodes=${node} Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"

slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 300); do
  state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.2
done
[ "$state" = "idle" ] || { echo "FAIL: the Slurm node did not come up (state '$state')"; exit 1; }
echo "slurm: node $node idle ($hardware)"

# Waits until none of the given jobs is queued or running; prints its state.
wait_for() {
  local start=$SECONDS
  while squeue -h -j "$1" 2>/dev/null | grep -q .; do
    if [ $((SECONDS - start)) -gt "$timeout_s" ]; then
      echo "FAIL: jobs $1 did not finish within ${timeout_s} s" >&2
      squeue >&2
      exit 1
    fi
    sleep 1
  done
}
job_state() { scontrol show job "$1" | grep -o 'JobState=[A-Z_]*' | head -n 1; }

# --- the study: the bundled study's 2 x 2 grid at 2 trials, made cheap
study=("$share/scenarios/panda_calibration_study.yaml" --trials 2
  --set steps.calibration.candidates=200 --set steps.calibration.validation_poses=20)
mkdir -p "$tmp/study"
: >"$tmp/study/shard_2"  # a file where shard 2 writes its folder: that shard fails
export TESTBED="$testbed"
read -r array merge < <("$share/slurm/submit.sh" -n 4 "$tmp/study" "${study[@]}")
echo "slurm: array job $array, merge job $merge (shard 2 made to fail)"

# Meanwhile, the same study in one process.
single_status=0
"$testbed" run --no-render -j 2 --out "$tmp/single" "${study[@]}" >"$tmp/single.log" 2>&1 ||
  single_status=$?
[ "$single_status" -eq 0 ] || { echo "FAIL: the one-process run exited $single_status"; cat "$tmp/single.log"; exit 1; }

wait_for "$array,$merge"
[ "$(job_state "$merge")" = "JobState=FAILED" ] ||
  { echo "FAIL: the merge of a study with a failed shard did not fail ($(job_state "$merge"))"; exit 1; }
grep -qF "1 of 4 shards did not finish: 2/4" "$tmp/study/logs/merge.log" &&
  grep -qF -- "--shard 2/4 --trials 2" "$tmp/study/logs/merge.log" &&
  grep -qF -- "--out $tmp/study/shard_2" "$tmp/study/logs/merge.log" &&
  grep -qF "$share/slurm/resubmit.sh $tmp/study" "$tmp/study/logs/merge.log" ||
  { echo "FAIL: the merge did not say which shard to rerun, and how"; cat "$tmp/study/logs/merge.log"; exit 1; }
echo "slurm: the merge named the failed shard and the resubmission"

rm "$tmp/study/shard_2"
read -r array merge < <("$share/slurm/resubmit.sh" "$tmp/study")
echo "slurm: resubmitted: array job $array, merge job $merge"
wait_for "$array,$merge"
tasks=$(scontrol show job "$array" | grep -c 'ArrayTaskId=' || true)
[ "$tasks" -eq 1 ] || { echo "FAIL: the resubmission ran $tasks tasks, not the one missing shard"; exit 1; }
for task in 0 1 2 3; do
  [ -f "$tmp/study/shard_$task/partial.json" ] || { echo "FAIL: array task $task wrote no partial"; exit 1; }
done
[ "$(job_state "$merge")" = "JobState=COMPLETED" ] ||
  { echo "FAIL: the merge job did not complete ($(job_state "$merge"))"; exit 1; }
grep -q '<testsuites name="testbed" tests="[1-9][0-9]*" failures="0" errors="0">' "$tmp/study/junit.xml" ||
  { echo "FAIL: the merge job's junit.xml does not say every expectation passed"; exit 1; }

status=0
for f in report.json trials.csv summary.csv; do
  if cmp "$tmp/single/$f" "$tmp/study/merged/$f"; then
    echo "same bytes: $f"
  else
    echo "FAIL: merged $f differs from the one-process run"
    diff "$tmp/single/$f" "$tmp/study/merged/$f" | head -n 20
    status=1
  fi
done
exit $status
