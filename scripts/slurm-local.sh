#!/usr/bin/env bash
# A one-node Slurm on this machine, to try the README's job array for real.
#
#   scripts/slurm-local.sh [start]   configure if needed, start what is not running, wait
#                                    until the node is idle
#   scripts/slurm-local.sh status    say what runs and how sinfo sees the node
#   scripts/slurm-local.sh stop      stop the daemons this script started
#
# Needs Debian's slurm-wlm and munge (apt-get install slurm-wlm munge) and root: the
# daemons write to /etc, /run and /var. Safe to run again: the munge key is made only when
# missing, slurm.conf is rewritten only when this script wrote it and the machine changed
# (then the Slurm daemons are restarted), and running daemons are left alone.
#
# The configuration suits a container: no cgroups (processes tracked through /proc, no
# task binding), no accounting database, one partition holding this machine with the
# CPUs and memory `slurmd -C` finds, CPUs handed out one by one so tasks share the node.
set -euo pipefail

CONF=${SLURM_CONF:-/etc/slurm/slurm.conf}
MARK="# Written by phonoscope scripts/slurm-local.sh"
KEY=/etc/munge/munge.key
RUN=/run/phonoscope-slurm       # which daemons this script started (for stop)
STATE=/var/lib/slurm            # controller state and slurmd spool
LOGS=/var/log/slurm
WAIT_S=${SLURM_LOCAL_WAIT_S:-60}

say() { echo "slurm-local: $*" >&2; }
die() { say "$*"; exit 1; }

# The pid in FILE if that process is alive and is NAME.
live_pid() {
  local file=$1 name=$2 pid
  [ -r "$file" ] || return 1
  pid=$(tr -dc '0-9' < "$file")
  [ -n "$pid" ] && [ -r "/proc/$pid/comm" ] && [ "$(cat "/proc/$pid/comm")" = "$name" ] || return 1
  echo "$pid"
}

node_name() { hostname -s; }

node_state() { sinfo -h -n "$(node_name)" -o %t 2>/dev/null | head -n 1; }

need_tools() {
  local t
  for t in munged munge unmunge mungekey slurmctld slurmd sinfo scontrol; do
    command -v "$t" >/dev/null || die "$t not found: apt-get install slurm-wlm munge"
  done
  [ "$(id -u)" -eq 0 ] || die "run as root: the daemons write to /etc, /run and /var"
}

# What slurm.conf should say for this machine.
wanted_conf() {
  local node hw
  node=$(node_name)
  # slurmd -C prints this machine's node line (CPUs, sockets, cores, threads, memory).
  hw=$(slurmd -C | grep '^NodeName=' | sed 's/^NodeName=[^ ]* //')
  cat <<EOF
$MARK
# A single-node cluster on $node for local tests; see that script.
ClusterName=phonoscope-local
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$STATE/slurmctld
SlurmdSpoolDir=$STATE/slurmd
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=$LOGS/slurmctld.log
SlurmdLogFile=$LOGS/slurmd.log
# No cgroups in a container: track processes through /proc, do not bind tasks.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
# No accounting database (sacct is not available; squeue and scontrol are).
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
# Hand out single CPUs and memory, so array tasks run side by side.
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
DefMemPerCPU=1024
# A node that was down comes back by itself once slurmd registers again.
ReturnToService=2
SlurmdTimeout=60
NodeName=$node NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  if [ ! -s "$KEY" ]; then
    say "making the munge key $KEY"
    mungekey --create --keyfile="$KEY"
    chown munge:munge "$KEY"
    chmod 0400 "$KEY"
  fi
  if ! live_pid /run/munge/munged.pid munged >/dev/null; then
    install -d -o munge -g munge -m 0755 /run/munge
    say "starting munged"
    runuser -u munge -- munged
    echo munged >> "$RUN/started"
  fi
  munge -n | unmunge >/dev/null || die "munge does not work: see /var/log/munge/munged.log"
}

# Writes slurm.conf when missing or when ours and out of date (then CHANGED=1).
CHANGED=0
write_conf() {
  local tmp
  tmp=$(mktemp)
  wanted_conf > "$tmp"
  if [ -e "$CONF" ] && cmp -s "$tmp" "$CONF"; then
    rm -f "$tmp"
    return 0
  fi
  if [ -e "$CONF" ] && ! grep -qxF "$MARK" "$CONF"; then
    rm -f "$tmp"
    die "$CONF exists and was not written by this script: leaving it alone"
  fi
  say "writing $CONF"
  install -d -m 0755 "$(dirname "$CONF")"
  install -m 0644 "$tmp" "$CONF"
  rm -f "$tmp"
  CHANGED=1
}

# stop_pid NAME PID: SIGTERM, then up to 10 s for it to go.
stop_pid() {
  local i
  say "stopping $1 ($2)"
  kill -TERM "$2"
  for i in $(seq 1 50); do
    kill -0 "$2" 2>/dev/null || return 0
    sleep 0.2
  done
}

stop_slurm() {
  local name pid
  for name in slurmd slurmctld; do
    pid=$(live_pid "/run/$name.pid" "$name") || continue
    stop_pid "$name" "$pid"
  done
}

start_slurm() {
  install -d -m 0755 "$STATE/slurmctld" "$STATE/slurmd" "$LOGS"
  if ! live_pid /run/slurmctld.pid slurmctld >/dev/null; then
    say "starting slurmctld"
    slurmctld
    echo slurmctld >> "$RUN/started"
  fi
  if ! live_pid /run/slurmd.pid slurmd >/dev/null; then
    say "starting slurmd"
    slurmd
    echo slurmd >> "$RUN/started"
  fi
}

wait_idle() {
  local node state resumed=0 i
  node=$(node_name)
  for i in $(seq 1 "$WAIT_S"); do
    state=$(node_state || true)
    case "$state" in
      idle|mix|mixed|alloc|allocated) say "node $node is $state"; return 0 ;;
      down*|drain*|drng*)
        # Left down or drained by an earlier configuration: put it back once.
        if [ "$resumed" -eq 0 ]; then
          scontrol update NodeName="$node" State=RESUME 2>/dev/null || true
          resumed=1
        fi ;;
    esac
    sleep 1
  done
  die "node $node not idle after ${WAIT_S}s (state '${state:-none}'): see $LOGS/slurmctld.log and $LOGS/slurmd.log"
}

cmd_start() {
  need_tools
  install -d -m 0755 "$RUN"
  touch "$RUN/started"
  start_munge
  write_conf
  if [ "$CHANGED" -eq 1 ]; then
    stop_slurm  # running daemons would keep the old node description
  fi
  start_slurm
  wait_idle
}

cmd_stop() {
  need_tools
  local name pid
  for name in slurmd slurmctld munged; do
    grep -qxF "$name" "$RUN/started" 2>/dev/null || continue
    case "$name" in
      munged) pid=$(live_pid /run/munge/munged.pid munged) || continue ;;
      *) pid=$(live_pid "/run/$name.pid" "$name") || continue ;;
    esac
    stop_pid "$name" "$pid"
  done
  rm -f "$RUN/started"
}

cmd_status() {
  local name file
  for name in munged slurmctld slurmd; do
    [ "$name" = munged ] && file=/run/munge/munged.pid || file="/run/$name.pid"
    if pid=$(live_pid "$file" "$name"); then echo "$name: running ($pid)"; else echo "$name: not running"; fi
  done
  echo "node $(node_name): $(node_state || true)"
}

case "${1:-start}" in
  start) cmd_start ;;
  stop) cmd_stop ;;
  status) cmd_status ;;
  *) echo "usage: $0 [start|stop|status]" >&2; exit 2 ;;
esac
