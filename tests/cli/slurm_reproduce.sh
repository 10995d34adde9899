#!/usr/bin/env bash
# A study on a real Slurm: starts a one-node cluster on this machine (munged, slurmctld and
# slurmd on localhost, configured in a temporary folder), submits the three-grain study at
# smoke size with 2 seeds through tools/slurm/reproduce.sh (a job array of 2 runs and the
# assembly after it), waits for both jobs, and checks that the assembled summary.json is the
# one a local `dem2d reproduce` of the same plan writes (every field but the run time). The
# daemons it started are stopped through their pid files whatever happens.
# Needs root and Debian's slurm-wlm and munge; skips (exit 77) without them:
#   apt-get install -y slurm-wlm munge      (.ci/run installs them in CI)
# Args: dem2d executable, source dir.
set -u
exe="$1"; src="$2"
skip() { echo "SKIP: $1; to run this test: as root, apt-get install -y slurm-wlm munge (CI's .ci/run does)"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root (the test cluster's SlurmUser is root)"
for t in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$t" > /dev/null || skip "$t not found"
done
tmp=$(mktemp -d)
stop_daemons() {
  for d in slurmd slurmctld munged; do
    f="$tmp/$d.pid"
    [ -s "$f" ] || continue
    p=$(cat "$f")
    kill "$p" 2> /dev/null || continue
    for _ in $(seq 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.2; done
    kill -9 "$p" 2> /dev/null || true
  done
}
cleanup() {
  [ -n "${SLURM_CONF:-}" ] && [ -s "$tmp/slurmctld.pid" ] && scancel --quiet --user=root 2> /dev/null
  stop_daemons
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
fail() {
  echo "FAIL: $1"
  for l in slurmctld slurmd munged; do
    [ -s "$tmp/$l.log" ] && { echo "--- last lines of $l.log"; tail -n 15 "$tmp/$l.log"; }
  done
  for l in "$tmp"/slurm_out/slurm/*.out; do [ -s "$l" ] && { echo "--- $l"; tail -n 15 "$l"; }; done
  exit 1
}
# ports of our own (two runs of this test at once must not meet)
base=$((20000 + ($$ % 10000) * 2))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/munge"
chmod 700 "$tmp/munge"
head -c 1024 /dev/urandom > "$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
       --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/munge.seed" \
  || fail "munged did not start"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=dem2dtest
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
MinJobAge=600
NodeName=localhost CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -c || fail "slurmctld did not start"
slurmd -N localhost || fail "slurmd did not start"
up=""
for _ in $(seq 120); do
  state=$(sinfo -h -n localhost -o '%T' 2> /dev/null | head -n 1)
  case "$state" in idle*|mixed*|allocated*) up=1; break;; esac
  sleep 0.5
done
[ -n "$up" ] || fail "the node did not come up within 60 s (state '$state')"
echo "ok   one-node Slurm up (node localhost: $state)"

# the study through Slurm
opts=(--size smoke --seeds 2)
line=$(bash "$src/tools/slurm/reproduce.sh" three_grains "${opts[@]}" --out "$tmp/slurm_out" --exe "$exe" --time=10) \
  || fail "tools/slurm/reproduce.sh failed"
echo "$line"
array=$(echo "$line" | awk '{print $2}'); asm=$(echo "$line" | awk '{print $6}')
[ -n "$array" ] && [ -n "$asm" ] || fail "no job ids in '$line'"
deps=$(scontrol show job "$asm" | grep -o 'Dependency=[^ ]*')
echo "$deps" | grep -q "afterok:$array" || fail "the assembly does not depend on the array (afterok): $deps"
echo "ok   assembly job $asm waits for array $array ($deps)"
done_=""
for _ in $(seq 480); do
  if [ -z "$(squeue -h -j "$array,$asm" 2> /dev/null)" ]; then done_=1; break; fi
  sleep 0.5
done
[ -n "$done_" ] || fail "the jobs did not end within 4 min"
for j in "${array}_0" "${array}_1" "$asm"; do
  st=$(scontrol show job "$j" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1)
  [ "$st" = "JobState=COMPLETED" ] || fail "job $j ended with $st"
  echo "ok   job $j $st"
done

# the same plan here
"$exe" reproduce three_grains "${opts[@]}" --out "$tmp/local" --quiet || fail "the local run failed"
python3 - "$tmp/slurm_out/summary.json" "$tmp/local/summary.json" <<'PY' || fail "the summaries differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for s in (a, b):
    s.pop("wall_s")
ok = a == b and a["samples"] == 2 and not a["missing"] and len(a["metrics"]) > 0
print(("ok   " if ok else "FAIL ") + f"summary.json through Slurm equals the local one ({len(a['metrics'])} metrics, "
      f"{len(a['checks'])} checks, runs {a['runs']})")
if not ok:
    for k in a:
        if a.get(k) != b.get(k): print(f"  differs: {k}")
sys.exit(0 if ok else 1)
PY
exit 0
