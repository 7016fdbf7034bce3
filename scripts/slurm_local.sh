#!/usr/bin/env bash
# A single-node Slurm on this machine, to try the job array of
# docs/reproduction.md before going to a cluster (Debian packages slurm-wlm
# and munge; run as root, no systemd needed).
#   scripts/slurm_local.sh start    # munged (if not running), slurmctld, slurmd
#   scripts/slurm_local.sh status   # sinfo and squeue
#   scripts/slurm_local.sh stop     # the daemons this script started
# Then, with the printed SLURM_CONF exported: sbatch / squeue / sacct as usual.
#   SLURM_DIR   state, spool, logs and slurm.conf (/tmp/ppo_tracking_slurm)
#   SLURM_PORT  slurmctld's port; slurmd takes the next one (6817)
set -eo pipefail
export PATH=/usr/bin:/usr/sbin:$PATH
dir=${SLURM_DIR:-/tmp/ppo_tracking_slurm}
port=${SLURM_PORT:-6817}
conf="$dir/slurm.conf"
host=$(hostname)

pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

write_conf() {
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  cat >"$conf" <<EOF
# Written by scripts/slurm_local.sh: one node, this machine.
ClusterName=ppo_tracking_local
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
# A loaded machine may answer late: never mark the node down (which would
# kill its jobs) for that.
SlurmdTimeout=0
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  if munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then return; fi
  mkdir -p /run/munge "$dir/munge"
  chown munge:munge /run/munge "$dir/munge"
  runuser -u munge -- /usr/sbin/munged --pid-file="$dir/munge/munged.pid"
  for _ in 1 2 3 4 5; do
    munge -n | unmunge >/dev/null 2>&1 && return
    sleep 1
  done
  echo "slurm_local: munged does not answer" >&2
  exit 1
}

case "${1:-}" in
  start)
    mkdir -p "$dir"
    write_conf
    start_munge
    pid_alive "$dir/slurmctld.pid" || slurmctld -f "$conf"
    sleep 2
    pid_alive "$dir/slurmd.pid" || slurmd -f "$conf"
    export SLURM_CONF="$conf"
    for _ in $(seq 1 20); do
      sinfo -h -o %T 2>/dev/null | grep -q idle && break
      sleep 1
    done
    sinfo
    echo "export SLURM_CONF=$conf"
    ;;
  status)
    SLURM_CONF="$conf" sinfo
    SLURM_CONF="$conf" squeue
    ;;
  stop)
    for pid_file in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
      if pid_alive "$pid_file"; then kill "$(cat "$pid_file")"; fi
    done
    echo "slurm_local: stopped the daemons started from $dir"
    ;;
  *)
    echo "usage: $0 start|status|stop" >&2
    exit 2
    ;;
esac
