#!/usr/bin/env bash
# Starts a throw-away single-node Slurm cluster on this machine (Debian slurm-wlm + munge), runs
# tools/slurm/turntable.sbatch as a 4-task array on a small animated scene, checks that the frames
# are complete and bit-identical to a single-process render, and stops the daemons. Needs root.
# Not part of the test suite (docs/batch.md).
#   tools/slurm/single-node-demo.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
pbrender="$build/pbrender"
[[ -x "$pbrender" ]] || { echo "no $pbrender: build first" >&2; exit 1; }
[[ $(id -u) -eq 0 ]] || { echo "needs root (starts munged, slurmctld, slurmd)" >&2; exit 1; }
for pkg in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" ||
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$pkg" >/dev/null
done

work="$(mktemp -d /tmp/pbrender-slurm.XXXXXX)"
chmod 755 "$work"
host="$(hostname -s)"
cpus="$(nproc)"
conf="$work/slurm.conf"
cleanup() {
  SLURM_CONF="$conf" scontrol shutdown >/dev/null 2>&1 || true  # slurmctld and slurmd
  for _ in $(seq 1 10); do
    [[ -f "$work/slurmctld.pid" ]] && kill -0 "$(cat "$work/slurmctld.pid")" 2>/dev/null || break
    sleep 1
  done
  for daemon in slurmd slurmctld munged; do
    [[ -f "$work/$daemon.pid" ]] && kill "$(cat "$work/$daemon.pid")" 2>/dev/null || true
  done
}
trap cleanup EXIT

# munge: a fresh key and socket in the work folder.
mkdir -p "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed" --force
export MUNGE_SOCKET="$work/munge/munge.socket"

cat > "$conf" <<CONF
ClusterName=pbrender-demo
SlurmctldHost=$host
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
SlurmctldPort=16817
SlurmdPort=16818
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=demo Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF="$conf"
slurmctld -f "$conf"
slurmd -f "$conf"
for _ in $(seq 1 30); do sinfo -h -o %T 2>/dev/null | grep -qE "idle|mix" && break; sleep 1; done
sinfo

# A small animated scene: 12 frames, 64², turntable + a track.
cat > "$work/scene.json" <<'SCENE'
{"version": 1, "models": [{"builtin": "sphere-grid"}],
 "render": {"width": 64, "height": 64, "msaa": 1},
 "animation": {"frames": 12, "turntable": "camera",
   "tracks": [{"path": "models[0].materials[\"*\"].roughness", "keys": [[0, 0.1], [11, 0.9]]}]}}
SCENE
cd "$work"
job=$(sbatch --parsable --array=0-3 --cpus-per-task=1 --chdir="$work" \
        --export=ALL,PBRENDER="$pbrender",SCENE=scene.json,OUT='slurm/f_####.exr',XDG_CACHE_HOME="$work/cache" \
        "$root/tools/slurm/turntable.sbatch")
echo "submitted array job $job"
for _ in $(seq 1 300); do
  [[ -z "$(squeue -h -j "$job" 2>/dev/null)" ]] && break
  sleep 1
done
sacct -j "$job" 2>/dev/null || true
cat pbrender-turntable_"$job"_*.log 2>/dev/null || true

XDG_CACHE_HOME="$work/cache" "$pbrender" -q render scene.json -o 'single/f_####.exr'
count=$(ls slurm | wc -l)
[[ "$count" -eq 12 ]] || { echo "FAIL: $count of 12 frames from the array" >&2; exit 1; }
for f in single/*.exr; do
  idiff -q -fail 0 -warn 0 "$f" "slurm/$(basename "$f")" >/dev/null ||
    { echo "FAIL: slurm/$(basename "$f") differs from the single-process frame" >&2; exit 1; }
done
echo "OK: 12 frames from a 4-task Slurm array, bit-identical to one process ($work)"
