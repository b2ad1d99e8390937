#!/usr/bin/env bash
# Sharded work on a real Slurm: a single-node cluster on localhost (Debian's slurm-wlm and munge, nothing
# installed at run time) runs packaging/slurm/submit.sh — a job array of 3 shards, then the dependent merge
# job — and the merged result must equal the unsharded command's (timing values excluded). Every daemon
# is started here in the foreground, is stopped by its recorded PID on exit, and dies with this script
# even if it is killed (parent-death signal); a detached watchdog then also ends what the daemons leave
# (slurmstepd, job steps, a waiting sbatch), found by a tag in their environment unique to this run.
#
# Cases are functions case_<name>; to add one (e.g. sweep), write case_sweep and append it to `cases`.
set -euo pipefail
: "${LB_BUILD:?}" "${LB_SOURCE:?}"
cli=$LB_BUILD/bin/lidarbench-cli
submit=$LB_SOURCE/packaging/slurm/submit.sh
started=$SECONDS

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

export PATH=$PATH:/usr/sbin:/sbin
for b in munged mungekey slurmctld slurmd sbatch sinfo scontrol setpriv; do
  command -v "$b" >/dev/null ||
    fail "$b not found: the Slurm test needs slurm-wlm and munge (packaging/debian-packages.txt)"
done
[ -x "$cli" ] || fail "$cli not built"

D=$(mktemp -d /tmp/lb-slurm.XXXXXX)
chmod 755 "$D"
pids=()   # daemons we started, in start order
names=()

# Every process this run starts inherits the tag (sbatch passes it to the jobs); slurmstepd, which slurmd
# starts with a clean environment, is recognised by the files it holds open in $D (slurmd's log).
export LB_SLURM_TEST_RUN=$D
tagged_pids() {  # processes of this run other than this shell and the caller
  { grep -lszx "LB_SLURM_TEST_RUN=$D" /proc/[0-9]*/environ; find /proc/[0-9]*/fd -lname "$D/*" 2>/dev/null; } |
    sed -n 's|^/proc/\([0-9]*\)/.*|\1|p' | sort -u | grep -vx -e "$$" -e "$BASHPID" -e "${watchdog:-0}" || true
}
kill_tagged() {
  local pid
  for pid in $(tagged_pids); do kill -KILL "$pid" 2>/dev/null || true; done
}
# Detached: when this script is gone without cleaning up (SIGKILL, a test timeout), end the rest.
setsid bash -c "$(declare -f tagged_pids kill_tagged)
  D='$D'; watchdog=\$\$
  while kill -0 $$ 2>/dev/null; do sleep 0.5; done
  kill_tagged; rm -rf '$D'" </dev/null >/dev/null 2>&1 &
watchdog=$!

stop_daemons() {
  local i pid
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do  # slurmd, slurmctld, then munged
    pid=${pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  pids=()
}
cleanup() {
  local rc=$?
  stop_daemons
  kill_tagged  # job steps the daemons may leave behind
  kill "$watchdog" 2>/dev/null || true
  if [ $rc -ne 0 ]; then
    for f in "$D"/log/* "$D"/*.parts/logs/*; do
      [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
    done
  fi
  rm -rf "$D"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

# start NAME COMMAND…: runs a daemon in the foreground under our supervision; SIGKILL if we die first.
start() {
  local name=$1
  shift
  setpriv --pdeathsig KILL -- "$@" >"$D/log/$name.out" 2>&1 &
  pids+=($!)
  names+=("$name")
}

# A TCP port nobody listens on.
free_port() {
  local p
  while :; do
    p=$((20000 + RANDOM % 30000))
    ss -Htln "sport = :$p" | grep -q . || { echo "$p"; return; }
  done
}

wait_for() {  # wait_for SECONDS DESCRIPTION COMMAND…
  local limit=$1 what=$2
  shift 2
  local end=$((SECONDS + limit))
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $end ] || fail "$what (gave up after ${limit}s)"
    for i in "${!pids[@]}"; do
      kill -0 "${pids[i]}" 2>/dev/null || fail "${names[i]} exited: $(tail -n 5 "$D/log/${names[i]}.out" "$D/log/${names[i]}.log" 2>/dev/null)"
    done
    sleep 0.2
  done
}

# --- munge --------------------------------------------------------------------------------------------
mkdir -p "$D/munge" "$D/log" "$D/state" "$D/spool" "$D/run"
chmod 700 "$D/munge"
mungekey --create --keyfile="$D/munge/munge.key"
chmod 600 "$D/munge/munge.key"
start munged munged -F --force --key-file="$D/munge/munge.key" --socket="$D/munge/munge.sock" \
  --pid-file="$D/munge/munged.pid" --log-file="$D/log/munged.log" --seed-file="$D/munge/munged.seed"
wait_for 10 "munged did not create its socket" test -S "$D/munge/munge.sock"

# --- slurm.conf -----------------------------------------------------------------------------------------
host=$(hostname -s)
mem=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 2048))
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
cat >"$D/slurm.conf" <<EOF
ClusterName=lbtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$D/munge/munge.sock
CredType=cred/munge
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/run/slurmctld.pid
SlurmdPidFile=$D/run/slurmd.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName=$host CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=lbtest Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$D/slurm.conf

start slurmctld slurmctld -D
wait_for 20 "slurmctld does not answer" scontrol ping
start slurmd slurmd -D
node_idle() { sinfo -h -N -o '%T' | grep -qx idle; }
wait_for 30 "the node did not become idle: $(sinfo -N 2>&1 | tail -n 1)" node_idle
echo "single-node Slurm up after $((SECONDS - started)) s"

# --- cases ----------------------------------------------------------------------------------------------
export LIDARBENCH_CLI=$cli
cd "$D"

# The report without its timing values (the top-level "timing" block of two-space indented JSON).
without_timing() { sed '/^  "timing": {/,/^  }/d' "$1"; }
same_without_timing() {  # same_without_timing A B
  diff <(without_timing "$1") <(without_timing "$2") >/dev/null || {
    diff <(without_timing "$1") <(without_timing "$2") | head -n 20
    fail "$2 differs from $1 (timings excluded)"
  }
}

# sharded NAME COMMAND ARGS… --out DIR: the command as 3 array tasks plus the merge job, waited for.
sharded() {
  local name=$1
  shift
  local t0=$SECONDS
  bash "$submit" --shards 3 --wait "$@" >"$D/$name.submit.log" 2>&1 ||
    fail "$name: submit.sh failed: $(cat "$D/$name.submit.log")"
  echo "$name: array of 3 + merge in $((SECONDS - t0)) s"
}

eval_args=(idler.density "sim:conveyor" --frames 6 --roi "channels>=6")
case_eval() {
  mkdir -p eval.full
  "$cli" eval "${eval_args[@]}" --json eval.full/eval.json --csv eval.full/eval.csv >/dev/null
  sharded eval eval "${eval_args[@]}" --out "$D/eval.merged"
  same_without_timing eval.full/eval.json eval.merged/eval.json
  # eval.csv: frame and tp,fp,fn per frame (the other columns are times).
  diff <(awk -F, '{print $1, $(NF-2), $(NF-1), $NF}' eval.full/eval.csv) \
    <(awk -F, '{print $1, $(NF-2), $(NF-1), $NF}' eval.merged/eval.csv) >/dev/null ||
    fail "eval.csv counts differ"
  grep -q '"tp"' eval.merged/eval.json || fail "merged eval.json has no counts"
}

run_args=(ground.z_threshold "sim:conveyor" --frames 5)
case_run() {
  "$cli" run "${run_args[@]}" --out run.full >/dev/null
  sharded run run "${run_args[@]}" --out "$D/run.merged"
  diff -r -x summary.json run.full run.merged >/dev/null || fail "run: merged frame files differ"
  [ -f run.merged/labels/frame_000004.label ] || fail "run: merged output lacks frame 4"
  same_without_timing run.full/summary.json run.merged/summary.json
}

cases=(eval run)
for c in "${cases[@]}"; do "case_$c"; done
stop_daemons
echo "slurm ok: ${cases[*]} merged equal unsharded; $((SECONDS - started)) s in all"
