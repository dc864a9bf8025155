#!/usr/bin/env bash
# The tank drain (best configuration: Wendland, delta-SPH, shifting; leapfrog, which time bins step)
# refined near the plate and the drain, with time bins off and on, against the unrefined coarse run
# (resolution 120: 3540 fluid particles) and the uniformly fine one (240: 14160), one run after
# another into out/tank_time_bins/<name> (2 threads; run nothing else meanwhile). A run already done
# is kept. Prints the breakthrough time, the water left then and the wall time of each.
#   [BUILD=build] [OUT=out/tank_time_bins] scripts/compare_tank_time_bins.sh
set -euo pipefail
cd "$(dirname "$0")/.."
sph="${BUILD:-build}/apps/sph/sph"
out=${OUT:-out/tank_time_bins}
mkdir -p "$out"
near="refinement={near: [{wall: plate, distance: 0.01}, {outlet: drain, distance: 0.01}]}"
best=(--set kernel=wendland --set smoothing_length=fixed --set density_diffusion=on --set shifting=on --set integrator=leapfrog)
run() {
  local name=$1
  shift
  if [ -f "$out/$name/summary.json" ]; then echo "$name: done before, kept"; return; fi
  echo "== $name"
  "$sph" run tank_drain --quiet --overwrite --out "$out/$name" --set vtk=off "${best[@]}" "$@" >/dev/null || true
}
run unrefined_3540 --set resolution=120
run refined_3540 --set resolution=120 --set "$near"
run refined_3540_bins --set resolution=120 --set "$near" --set time_bins=on
run unrefined_14160 --set resolution=240
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
print("| run | breakthrough [s] | water left then | steps | sub-steps | wall s |")
print("|---|---|---|---|---|---|")
for name in ["unrefined_3540", "refined_3540", "refined_3540_bins", "unrefined_14160"]:
    s = json.load(open(f"{out}/{name}/summary.json"))
    v = s.get("validation", {})
    b = v.get("breakthrough_time", "")
    left = v.get("fluid_volume_fraction_at_breakthrough", "")
    print(f"| {name} | {b} | {left} | {s['steps']} | {s.get('time_bins', {}).get('sub_steps', s['steps'])} | {s['wall_seconds']:.0f} |")
PY
