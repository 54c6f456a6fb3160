#!/usr/bin/env bash
# A real single-node Slurm runs a Tamarin suite as a job array, and the merged report is the one
# a single process gives: the same verdicts, summary line and exit code, byte-identical images.
#
#   slurm_job_array_test.sh TAMARIN SOURCE_DIR
#
# munged, slurmctld and slurmd (Debian's munge and slurm-wlm) are configured here in a scratch
# folder, on ports of their own, started in the foreground as children of this script and
# stopped by their PIDs. The suite is docs/slurm's example: workspaces/gallery and
# workspaces/effects at 64x64, 3 frames each (42 work items), over 4 shards
# (docs/slurm/replay-array.sbatch), then the merge job (docs/slurm/replay-merge.sbatch) with
# --dependency=afterany. One golden is swapped for another technique's, so a mismatch is among
# the verdicts. Exit 77 (skipped) when not root: the daemons need it.
set -euo pipefail
tamarin=${1:?usage: $0 TAMARIN SOURCE_DIR}
src=${2:?usage: $0 TAMARIN SOURCE_DIR}
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm test: skipped: munged, slurmctld and slurmd run as root here, and this is not root"
  exit 77
fi
for tool in munged slurmctld slurmd sbatch scontrol sinfo; do
  command -v "$tool" >/dev/null || PATH=$PATH:/usr/sbin:/sbin
  command -v "$tool" >/dev/null || { echo "slurm test: error: $tool is missing (Debian: munge, slurm-wlm)"; exit 1; }
done

work=$(mktemp -d /tmp/tamarin-slurm.XXXXXX)
pids=()
fail() {
  echo "slurm test: FAILED: $*"
  for log in "$work"/*.log "$work"/results/*.out; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 25 "$log"; }
  done
  exit 1
}
stop_daemons() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap stop_daemons EXIT

host=$(hostname -s)
base=$((20000 + ($$ % 2000) * 2))  # two ports of our own, away from Slurm's 6817/6818
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/results"
chmod 700 "$work/munge"
head -c 1024 /dev/urandom >"$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket

munged --foreground --force --socket="$socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munge.seed" --log-file="$work/munged.log" \
  >>"$work/munged.log" 2>&1 &
pids+=($!)

conf=$work/slurm.conf
cat >"$conf" <<CONF
ClusterName=tamarin-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
SlurmctldTimeout=60
SlurmdTimeout=60
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=tamarin Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
# slurmd 22.05 loads a cgroup plugin even with proctrack/linuxproc and task/none, and its
# autodetection needs a cgroup file system on /sys/fs/cgroup, which CI's fresh root (a chroot
# with /sys bound without its submounts) lacks. Naming the plugin skips the detection; nothing
# here uses cgroups, so its mount point is an empty folder of our own.
mkdir -p "$work/cgroup"
printf 'CgroupPlugin=cgroup/v1\nCgroupMountpoint=%s\n' "$work/cgroup" >"$work/cgroup.conf"
export SLURM_CONF=$conf
# The munge socket is where munged was told; the Slurm clients find it through AuthInfo.
for _ in $(seq 100); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not open $socket"

slurmctld -D -i -f "$conf" >>"$work/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$conf" -N "$host" >>"$work/slurmd.log" 2>&1 &
pids+=($!)
# Bounded waits for the daemons to come up (a failure prints their logs).
for _ in $(seq 120); do scontrol ping 2>/dev/null | grep -q UP && break; sleep 0.5; done
scontrol ping | grep -q UP || fail "slurmctld did not answer"
for _ in $(seq 120); do
  state=$(sinfo -h -N -o %T 2>/dev/null | head -n 1)
  case $state in idle*|mixed*|allocated*) break ;; down*|drain*) scontrol update nodename="$host" state=resume || true ;; esac
  sleep 0.5
done
case $state in idle*|mixed*|allocated*) ;; *) fail "node $host is '$state', not idle" ;; esac

# The suite, the goldens (one swapped), and the single-process run to compare with.
suite=$work/suite.toml
printf 'workspaces = ["%s", "%s"]\n' "$src/workspaces/gallery" "$src/workspaces/effects" >"$suite"
flags=(--size 64x64 --frames 3)
"$tamarin" replay --suite "$suite" "${flags[@]}" --update-goldens "$work/golden" --out "$work/golden-out" \
  --no-progress >"$work/goldens.log" 2>&1 || fail "replay --update-goldens failed"
cp "$work/golden/gallery/sphere_map/frame_0001.png" "$work/golden/gallery/cube_map/frame_0001.png"
set +e
"$tamarin" replay --suite "$suite" "${flags[@]}" --compare "$work/golden" --out "$work/single" \
  --report "$work/single.json" --no-progress >"$work/single.log" 2>&1
single_rc=$?
set -e
[ "$single_rc" -eq 1 ] || fail "the single run exited $single_rc, expected 1 (one mismatch)"
items=$(grep -c '"item": ' "$work/single.json")
[ "$items" -ge 40 ] || fail "the suite has $items work items, expected at least 40"

export TAMARIN=$tamarin
results=$work/results
cd "$work"
array=$(sbatch --parsable --array=0-3 --output="$results/array-%a.out" \
  "$src/docs/slurm/replay-array.sbatch" "$suite" "$work/golden" "$results" "${flags[@]}") || fail "sbatch of the array failed"
set +e
sbatch --wait --dependency="afterany:$array" --output="$results/merge.out" \
  "$src/docs/slurm/replay-merge.sbatch" "$results" >/dev/null
merge_rc=$?
set -e
for k in 0 1 2 3; do
  [ -s "$results/shard-$k.json" ] && [ -s "$results/shard-$k.xml" ] || fail "shard $k wrote no JSON and JUnit report"
done
[ "$merge_rc" -eq "$single_rc" ] || fail "the merge job exited $merge_rc, the single run $single_rc"

summary() { grep -o 'compare: .*' "$1" | head -n 1; }
[ -n "$(summary "$work/single.log")" ] || fail "the single run printed no summary"
[ "$(summary "$results/merge.out")" = "$(summary "$work/single.log")" ] ||
  fail "summaries differ: merged '$(summary "$results/merge.out")', single '$(summary "$work/single.log")'"
verdicts() { grep -o '"workspace": "[^"]*", "item": [0-9]*, "technique": "[^"]*", "frame": [0-9]*, "status": "[^"]*"' "$1"; }
diff <(verdicts "$work/single.json") <(verdicts "$results/all.json") >"$work/verdicts.diff" ||
  fail "verdicts differ: $(head -n 5 "$work/verdicts.diff")"
[ "$(verdicts "$results/all.json" | grep -c '"status": "mismatch"')" -eq 1 ] || fail "expected exactly one mismatch"

# Byte-identical frames and difference images, and the same files on both sides.
images() { (cd "$1" && find . -type f -name 'frame_*.png' | sort); }
diff <(images "$work/single") <(images "$results/images") >"$work/files.diff" ||
  fail "the shards wrote other files than the single run: $(head -n 5 "$work/files.diff")"
count=0
while read -r file; do
  cmp -s "$work/single/$file" "$results/images/$file" || fail "$file differs between the single run and the shards"
  count=$((count + 1))
done < <(images "$work/single")
echo "slurm test: $items work items over 4 shards on $host; merged verdicts, summary, exit code $merge_rc and $count images equal the single run's"
