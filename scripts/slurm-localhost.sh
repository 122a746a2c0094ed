#!/bin/sh
# A one-node Slurm on this machine, for trying scripts/survey.slurm:
# installs Debian's slurmctld, slurmd and munge when missing (as root), writes
# a slurm.conf for localhost into STATE (default /tmp/magswim-slurm) and starts
# munged, slurmctld and slurmd there. Then:
#   export SLURM_CONF=STATE/slurm.conf; scripts/survey-submit.sh 2 20 out/survey
#   scripts/slurm-localhost.sh stop        # stops the three daemons
set -eu
STATE=${STATE:-/tmp/magswim-slurm}
if [ "${1:-start}" = stop ]; then
    for p in slurmd slurmctld munged; do
        [ -f "$STATE/$p.pid" ] && kill "$(cat "$STATE/$p.pid")" 2>/dev/null || true
    done
    exit 0
fi
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurmctld slurmd slurm-client munge
fi
mkdir -p "$STATE/spool" "$STATE/ctld" "$STATE/munge" "$STATE/log"
# munge: its own key and socket under STATE
[ -f "$STATE/munge/munge.key" ] || { dd if=/dev/urandom of="$STATE/munge/munge.key" bs=1024 count=1 2>/dev/null; }
chmod 700 "$STATE/munge"; chmod 400 "$STATE/munge/munge.key"
munged --force --key-file="$STATE/munge/munge.key" --socket="$STATE/munge/munge.socket" \
       --pid-file="$STATE/munged.pid" --log-file="$STATE/log/munged.log" --seed-file="$STATE/munge/munge.seed"
node=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
cat > "$STATE/slurm.conf" <<CONF
ClusterName=magswim-local
SlurmctldHost=$node
AuthType=auth/munge
AuthInfo=socket=$STATE/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/log/slurmctld.log
SlurmdLogFile=$STATE/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$node CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$STATE/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in 1 2 3 4 5 6 7 8 9 10; do
    sinfo -h -o %T 2>/dev/null | grep -q idle && break
    sleep 1
done
sinfo
echo "export SLURM_CONF=$SLURM_CONF"
