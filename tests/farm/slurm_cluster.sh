#!/bin/bash
# A private single-node Slurm cluster for tests, on loopback ports (docs/FARM.md
# "Testing": tested with Debian 12's slurm-wlm 22.05 and munge, no systemd). Source this file, then:
#   slurm_cluster_start   # sets SLURM_CLUSTER_DIR and exports SLURM_CONF; returns 77 when Slurm or
#                         # munge is not installed or cannot start here (the caller skips)
#   slurm_cluster_stop    # stops slurmd, slurmctld and munged by PID, removes the directory;
#                         # safe to call twice and from a trap
# Nothing outside the mktemp directory is touched: its own munge key and socket, its own ports
# (picked free, so parallel runs and a real Slurm on the machine do not collide), state, spool,
# logs and PID files. Needs root (slurmd runs jobs as the submitting user) and no systemd.

SLURM_CLUSTER_DIR=""
SLURM_CLUSTER_PIDS=()   # munged slurmctld slurmd, in start order

slurm_cluster_log() { printf '[%6.2fs] %s\n' "$(($(date +%s%N) - ${SLURM_CLUSTER_T0:-$(date +%s%N)}))e-9" "$*" >&2; }

# Two free TCP ports on 127.0.0.1 (bound to port 0 by the kernel, then released).
slurm_cluster_free_ports() {
  python3 - <<'PY'
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks: s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in socks))
for s in socks: s.close()
PY
}

# Waits up to $2 seconds for command $1 to succeed.
slurm_cluster_wait() {
  local cmd=$1 limit=$2 i
  for ((i = 0; i < limit * 10; i++)); do
    if eval "$cmd" >/dev/null 2>&1; then return 0; fi
    sleep 0.1
  done
  return 1
}

slurm_cluster_start() {
  SLURM_CLUSTER_T0=$(date +%s%N)
  local tool
  for tool in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol python3; do
    if ! command -v "$tool" >/dev/null; then
      echo "SKIP: $tool not found (apt-get install slurm-wlm munge; tools/install-deps.sh)" >&2
      return 77
    fi
  done
  if [ "$(id -u)" != 0 ]; then
    echo "SKIP: the private Slurm cluster needs root (slurmd runs jobs as their user)" >&2
    return 77
  fi
  local d
  d=$(mktemp -d "${TMPDIR:-/tmp}/iat-slurm.XXXXXX")
  SLURM_CLUSTER_DIR=$d
  mkdir -p "$d/munge" "$d/log" "$d/state" "$d/spool" "$d/run"
  chmod 0711 "$d" "$d/munge"

  # munge: a fresh key and a private socket; Slurm finds it through AuthInfo=socket=...
  dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$d/munge/munge.key"
  slurm_cluster_daemon munged \
    "munge -S '$d/munge/munge.socket' -n | unmunge -S '$d/munge/munge.socket'" 10 "$d/log/munged.log" \
    munged -F -f --socket="$d/munge/munge.socket" --key-file="$d/munge/munge.key" \
    --pid-file="$d/munge/munged.pid" --log-file="$d/log/munged.log" \
    --seed-file="$d/munge/munged.seed" || return 77

  local ports ctld_port slurmd_port host
  ports=$(slurm_cluster_free_ports)
  ctld_port=${ports% *}
  slurmd_port=${ports#* }
  host=$(hostname -s)
  cat >"$d/slurm.conf" <<CONF
# Private single-node test cluster (tests/farm/slurm_cluster.sh); everything under $d.
ClusterName=iattest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
# cred_expire also sets how long a requeued job waits before it starts again (default 120 s).
AuthInfo=socket=$d/munge/munge.socket,cred_expire=10
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MinJobAge=600
KillWait=5
# Frequent scheduling passes, so a requeued job starts as soon as it may (tests, not production).
SchedulerParameters=sched_interval=2,bf_interval=2
MpiDefault=none
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/run/slurmctld.pid
SlurmdPidFile=$d/run/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$d/slurm.conf

  slurm_cluster_daemon slurmctld "scontrol ping | grep -q UP" 20 "$d/log/slurmctld.log" \
    slurmctld -D -i -f "$SLURM_CONF" || return 77
  slurm_cluster_log "slurmctld port $ctld_port"
  # Registered and idle, i.e. ready to run jobs.
  slurm_cluster_daemon slurmd "sinfo -h -N -o %t | grep -qx idle" 30 "$d/log/slurmd.log" \
    slurmd -D -f "$SLURM_CONF" || return 77
  slurm_cluster_log "slurmd port $slurmd_port"
  return 0
}

# Starts a daemon in the background (its PID kept), then waits up to $3 s for check command $2;
# on failure prints why (the tail of log $4) and stops what runs. Usage:
#   slurm_cluster_daemon NAME CHECK SECONDS LOG COMMAND...
slurm_cluster_daemon() {
  local name=$1 check=$2 limit=$3 log=$4
  shift 4
  "$@" >"$SLURM_CLUSTER_DIR/log/$name.stdout" 2>&1 &
  SLURM_CLUSTER_PIDS+=($!)
  if ! slurm_cluster_wait "$check" "$limit"; then
    echo "SKIP: $name does not start here: $(tail -3 "$log" 2>/dev/null)" >&2
    slurm_cluster_stop
    return 77
  fi
  slurm_cluster_log "$name up (pid $!)"
}

# Stops one daemon by PID: up to $2 seconds' grace, then TERM, then KILL.
slurm_cluster_stop_pid() {
  local pid=$1 grace=$2 i
  for ((i = 0; i < grace * 10; i++)); do
    kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null; return 0; }
    sleep 0.1
  done
  kill -TERM "$pid" 2>/dev/null
  for ((i = 0; i < 30; i++)); do
    kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null; return 0; }
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  return 0
}

slurm_cluster_stop() {
  [ -n "$SLURM_CLUSTER_DIR" ] || return 0
  local n=${#SLURM_CLUSTER_PIDS[@]} i
  # Ask Slurm to shut down cleanly (it ends running jobs), then make sure by PID, newest first.
  if [ "$n" -ge 2 ]; then scontrol shutdown >/dev/null 2>&1; fi
  for ((i = n - 1; i >= 0; i--)); do
    if [ "$i" -eq 0 ]; then kill -TERM "${SLURM_CLUSTER_PIDS[0]}" 2>/dev/null; fi
    slurm_cluster_stop_pid "${SLURM_CLUSTER_PIDS[$i]}" 10
  done
  if [ -n "${SLURM_CLUSTER_KEEP:-}" ]; then
    echo "kept $SLURM_CLUSTER_DIR (SLURM_CLUSTER_KEEP)" >&2
  else
    rm -rf "$SLURM_CLUSTER_DIR"
  fi
  SLURM_CLUSTER_DIR=""
  SLURM_CLUSTER_PIDS=()
  slurm_cluster_log "all daemons stopped"
}
