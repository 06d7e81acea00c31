#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for the tests of `droplab sweep --slurm`
# (README, "Studies"): munged, slurmctld and slurmd from Debian's munge and slurm-wlm, all
# under DIR, with their own key, socket, ports and logs, so that nothing of the machine's own
# configuration is read or changed.
#   scripts/slurm-local.sh start DIR   start them; prints the line to eval (SLURM_CONF=...),
#                                      and fails, with the daemons' logs, if the node does
#                                      not come up idle within a minute
#   scripts/slurm-local.sh stop DIR    stop them
# Needs root (the daemons' users) and munge and slurm-wlm installed (scripts/test.sh installs
# them).
set -euo pipefail
what=${1:-}
dir=${2:-}
if [ -z "$what" ] || [ -z "$dir" ]; then
  echo "usage: scripts/slurm-local.sh start|stop DIR" >&2
  exit 1
fi
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

stop() {
  for pidfile in "$dir"/slurmd.pid "$dir"/slurmctld.pid "$dir"/munge/munged.pid; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
}

if [ "$what" = stop ]; then
  stop
  exit 0
fi
[ "$what" = start ] || { echo "slurm-local.sh: expected start or stop, got $what" >&2; exit 1; }
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm-local.sh: the Slurm daemons need root here" >&2
  exit 1
fi
for p in munged mungekey slurmctld slurmd sinfo; do
  command -v "$p" >/dev/null || { echo "slurm-local.sh: no $p (install munge and slurm-wlm)" >&2; exit 1; }
done
stop  # what an earlier test left running
rm -rf "$dir"/state "$dir"/spool "$dir"/log "$dir"/munge
mkdir -p "$dir"/state "$dir"/spool "$dir"/log "$dir"/munge
chmod 700 "$dir"/munge
mungekey -c -k "$dir"/munge/munge.key -f
munged --key-file="$dir"/munge/munge.key --socket="$dir"/munge/munge.socket \
  --pid-file="$dir"/munge/munged.pid --log-file="$dir"/munge/munged.log \
  --seed-file="$dir"/munge/seed --force

# Two ports free now, from the unprivileged range above the usual Slurm ones.
port=$(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(" ".join(str(x.getsockname()[1]) for x in s))')
read -r ctld_port node_port <<<"$port"
cat >"$dir"/slurm.conf <<CONF
ClusterName=droplab-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldPort=$ctld_port
SlurmdPort=$node_port
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=localhost NodeHostname=$(hostname) CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir"/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 600); do
  if sinfo -h -o %t 2>/dev/null | grep -qx idle; then
    echo "SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.1
done
echo "slurm-local.sh: the node did not come up idle in a minute; the logs:" >&2
tail -n 20 "$dir"/log/*.log "$dir"/munge/munged.log >&2 || true
stop
exit 1
