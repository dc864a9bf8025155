#!/usr/bin/env bash
# The halo against the particles a process holds (the weak-scaling model's input): the dam break
# at several resolutions over 2, 3 and 4 processes (one thread each, oversubscribed: only the
# counts are read, not the time), a few steps each. Prints each process's own particles, halo
# copies and bytes sent a step, and the model's halo: the cuts' length through the particles times
# the halo's width, both in spacings.
#   bench/mpi_halo.sh [BUILD] [RESOLUTIONS...]   (the defaults: build, 100 200 400)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
resolutions=(100 200 400)
[ $# -gt 0 ] && resolutions=("$@")
sph=$build/apps/sph/sph
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_WAIT_POLICY=PASSIVE
echo "| resolution | processes | own particles | halo copies | halo / own | bytes sent a step (per process) |"
echo "|---|---|---|---|---|---|"
for r in "${resolutions[@]}"; do
  for np in 2 3 4; do
    out=$work/${r}_$np
    # 12 steps at this resolution's first time step.
    end=$(python3 -c "print(12 * 0.25 * 1.3 * 0.146 / $r / 30)")
    mpirun -np "$np" --oversubscribe "$sph" run dam_break --set resolution="$r" --set end_time="$end" --set vtk=off \
      --set pictures=[] --set output_interval=1 --quiet --threads 1 --out "$out" 2>/dev/null
    python3 - "$out/summary.json" "$r" "$np" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); p = s["processes"]
own, halo, sent = p["own_particles"], p["halo_copies"], p["bytes_sent"]
steps = s["steps"]
ratio = " / ".join(f"{h / o:.4f}" for h, o in zip(halo, own))
mb = " / ".join(f"{b / steps / 1e6:.2f} MB" for b in sent)
owns = " / ".join(str(int(o)) for o in own)
halos = " / ".join(str(int(h)) for h in halo)
print(f"| {sys.argv[2]} | {sys.argv[3]} | {owns} | {halos} | {ratio} | {mb} |")
PY
  done
done
