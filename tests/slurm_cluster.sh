#!/usr/bin/env bash
# A private one-node Slurm cluster in a folder, for tests
# (../shared/spec/SLURM_NOTES.md: what was measured to work here).
#   slurm_cluster.sh start DIR   start munged, slurmctld, slurmd; wait until
#                                the node is idle; exit 0, or 2 with the
#                                reason on stdout when Slurm cannot start
#   slurm_cluster.sh stop DIR    stop the three daemons by their pid files
#                                (never by name) and remove DIR
set -u
cmd=$1
dir=$2

stop() {
  for f in "$dir"/slurmd.pid "$dir"/slurmctld.pid "$dir"/munged.pid; do
    [ -f "$f" ] || continue
    pid=$(cat "$f" 2>/dev/null)
    [ -n "$pid" ] || continue
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$dir"
}

if [ "$cmd" = stop ]; then
  stop
  exit 0
fi

for p in munged slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$p" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$p" ]; then
    echo "no $p (apt-get install slurm-wlm munge: scripts/install-deps.sh)"
    exit 2
  fi
done
export PATH=$PATH:/usr/sbin
mkdir -p "$dir"/state "$dir"/spool
host=$(hostname -s)
read -r port1 port2 < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("", 0))
print(*[x.getsockname()[1] for x in s])')

head -c 1024 /dev/urandom > "$dir"/munge.key
chmod 0400 "$dir"/munge.key
munged --key-file="$dir"/munge.key --socket="$dir"/munge.sock \
  --pid-file="$dir"/munged.pid --log-file="$dir"/munged.log \
  --seed-file="$dir"/munge.seed -f || { echo "munged did not start"; exit 2; }

cat > "$dir"/slurm.conf <<CONF
ClusterName=kubirtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldPort=$port1
SlurmdPort=$port2
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld || { echo "slurmctld did not start (see $dir/slurmctld.log)"; exit 2; }
slurmd || { echo "slurmd did not start (see $dir/slurmd.log)"; exit 2; }
for _ in $(seq 150); do
  state=$(sinfo -h -o %T 2>/dev/null)
  if [ "$state" = idle ]; then exit 0; fi
  sleep 0.1
done
echo "the node did not come up idle in 15 s (sinfo: '${state:-}')"
exit 2
