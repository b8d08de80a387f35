#!/usr/bin/env bash
# A one-node Slurm cluster on 127.0.0.1 for the length of one command:
#
#   scripts/slurm-local.sh run -- COMMAND [ARGS...]
#
# writes munge's key and a slurm.conf under a fresh temporary folder, starts munged, slurmctld and
# slurmd (in the foreground, backgrounded here, PIDs kept), waits for the node to be idle, runs COMMAND
# with SLURM_CONF pointing at the cluster, then cancels what is left and stops the three daemons by PID
# (TERM, then KILL after 10 s), whatever COMMAND did. Exit: COMMAND's status; 2 if the cluster could
# not start (the daemons' logs are printed). Needs root and Debian's slurmctld, slurmd, slurm-client
# and munge (scripts/install-deps.sh installs them). Nothing outside the temporary folder is written.
set -uo pipefail

usage() {
  echo "usage: scripts/slurm-local.sh run -- COMMAND [ARGS...]" >&2
  exit 2
}
[ $# -ge 3 ] && [ "$1" = run ] && [ "$2" = -- ] || usage
shift 2

for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel; do
  if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
    echo "slurm-local: $tool not found; install slurmctld slurmd slurm-client munge (scripts/install-deps.sh)" >&2
    exit 2
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm-local: the daemons run as root here (SlurmUser=root); run as root" >&2
  exit 2
fi
export PATH="$PATH:/usr/sbin"

dir=$(mktemp -d /tmp/slurm-local.XXXXXX)
chmod 0755 "$dir"
pids=()

# A TCP port on 127.0.0.1 that nothing listens on (bash's /dev/tcp: a refused connect is free).
free_port() {
  local port
  for _ in $(seq 1 200); do
    port=$((20000 + RANDOM % 40000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return 0
    fi
  done
  return 1
}

stop_pid() {  # TERM, then KILL after 10 s; a zombie counts as stopped
  local pid=$1
  kill -TERM "$pid" 2>/dev/null || return 0
  for _ in $(seq 1 100); do
    state=$(awk '{print $3}' "/proc/$pid/stat" 2>/dev/null) || return 0
    [ "$state" = Z ] && return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  return 0
}

cleanup() {
  if [ -f "$dir/slurm.conf" ] && [ ${#pids[@]} -ge 2 ]; then
    SLURM_CONF="$dir/slurm.conf" timeout 10 scancel --full --quiet --user=root 2>/dev/null
  fi
  # slurmd, slurmctld, munged: the reverse of their start order.
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do stop_pid "${pids[i]}"; done
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

fail_start() {
  echo "slurm-local: $1" >&2
  for log in "$dir"/*.log; do
    [ -s "$log" ] && { echo "--- $log" >&2; tail -20 "$log" >&2; }
  done
  exit 2
}

# munge: its own key, socket, pid, log and seed files.
mkdir -p "$dir/munge" "$dir/spool" "$dir/state"
chmod 0700 "$dir/munge"
mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1 || fail_start "mungekey failed"
munged -F --key-file="$dir/munge/munge.key" --socket="$dir/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munge/munge.seed" --force >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 1 50); do [ -S "$dir/munge.socket" ] && break; sleep 0.1; done
[ -S "$dir/munge.socket" ] || fail_start "munged did not start"

ctld_port=$(free_port) || fail_start "no free port for slurmctld"
slurmd_port=$(free_port) || fail_start "no free port for slurmd"
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
cat > "$dir/slurm.conf" <<EOF
ClusterName=swarm-inspect-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SwitchType=switch/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
SchedulerParameters=batch_sched_delay=0
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$dir/slurm.conf"

slurmctld -D -c -f "$SLURM_CONF" >"$dir/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$dir/slurmd.out.log" 2>&1 &
pids+=($!)

state=""
for _ in $(seq 1 30); do
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || fail_start "a daemon (PID $pid) exited while starting"; done
  state=$(timeout 5 sinfo -h -n localhost -o %T 2>/dev/null | head -1)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || fail_start "the node is not idle after 30 s (state: '${state:-none}')"
echo "slurm-local: one-node cluster up (SLURM_CONF=$SLURM_CONF)" >&2

"$@"
status=$?
exit "$status"
