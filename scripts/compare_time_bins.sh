#!/usr/bin/env bash
# Local time stepping against the same runs without it, one run after another into out/time_bins/<name>
# (2 threads; run nothing else meanwhile): the default dam break under leapfrog (or INTEGRATOR), unrefined and with a
# zone over the floor and the bottom tenth (y < L/5: with the default band of 12 spacings, and with
# one of 4, which reaches the fine h) and quarter (y < L/2) of the column, each with time_bins off
# and on, to END (0.3 s, the Martin & Moyce table, unless given); then the hydrostatic tank (resolution 12, to 2 s)
# with a floor zone whose band (4 spacings) reaches the fine h. Prints the cost of each and the front's
# and height's difference between the binned run and the same run without bins.
#   [BUILD=build] [OUT=out/time_bins] [INTEGRATOR=leapfrog] scripts/compare_time_bins.sh [END]
set -euo pipefail
cd "$(dirname "$0")/.."
sph="${BUILD:-build}/apps/sph/sph"
out=${OUT:-out/time_bins}
end=${1:-0.3}
integrator=${INTEGRATOR:-leapfrog}
mkdir -p "$out"
run() {
  local name=$1
  shift
  echo "== $name"
  "$sph" run "$@" --quiet --overwrite --out "$out/$name" --set vtk=off --set integrator="$integrator" >/dev/null || true
}
for bins in off on; do
  run "unrefined_$bins" dam_break --set end_time="$end" --set time_bins=$bins
  run "tenth_$bins" dam_break --set end_time="$end" --set time_bins=$bins --set "refinement.zones=[{rectangle: [0, 0, 4*L, L/5]}]"
  run "tenth_narrow_$bins" dam_break --set end_time="$end" --set time_bins=$bins --set "refinement.zones=[{rectangle: [0, 0, 4*L, L/5]}]" \
    --set refinement.transition=4
  run "quarter_$bins" dam_break --set end_time="$end" --set time_bins=$bins --set "refinement.zones=[{rectangle: [0, 0, 4*L, L/2]}]"
  run "still_water_$bins" hydrostatic --set resolution=12 --set end_time=2 --set kernel=wendland --set density_diffusion=on \
    --set shifting=on --set "refinement.zones=[{rectangle: [0, 0, 0.2, 0.1]}]" --set refinement.transition=4 --set time_bins=$bins
done
python3 - "$out" <<'EOF'
import csv, json, sys
out = sys.argv[1]
print("| run | bins | fluid at end | steps | sub-steps | evaluations (10^6) | wall s | wall / unrefined's |")
print("|---|---|---|---|---|---|---|---|")
base = json.load(open(f"{out}/unrefined_off/summary.json"))["wall_seconds"]
for name in ["unrefined", "tenth", "tenth_narrow", "quarter"]:
    for bins in ["off", "on"]:
        s = json.load(open(f"{out}/{name}_{bins}/summary.json"))
        tb = s.get("time_bins", {})
        fluid = list(csv.DictReader(open(f"{out}/{name}_{bins}/diagnostics.csv")))[-1]["fluid_particles"]
        evaluations = f"{tb['particle_evaluations'] / 1e6:.1f}" if tb else ""
        print(f"| {name} | {bins} | {fluid} | {s['steps']} | {tb.get('sub_steps', s['steps'])} | {evaluations} | "
              f"{s['wall_seconds']:.1f} | {s['wall_seconds'] / base:.2f} |")
for bins in ["off", "on"]:
    s = json.load(open(f"{out}/still_water_{bins}/summary.json"))
    v = s["validation"]
    print(f"still water, bins {bins}: peak speed / sqrt(gH) {v['max_speed_over_sqrt_gH']['max_over_time']:.4f}, "
          f"pressure error final {v['pressure_error_l2']['final']:.4f}, largest {v['pressure_error_l2']['max_over_time']:.4f}, "
          f"steps {s['steps']}, sub-steps {s.get('time_bins', {}).get('sub_steps', s['steps'])}, wall {s['wall_seconds']:.1f} s")
EOF
for name in tenth tenth_narrow quarter; do
  echo "$name, bins on against off:"
  python3 scripts/front_difference.py "$out/${name}_on" "$out/${name}_off"
done
