#!/usr/bin/env bash
# The wall models side by side (docs/reports/validation.md#walls), one run after another on one
# thread into out/walls/<name> (or OUT; a run whose summary.json exists is kept):
#   - Poiseuille and Couette start-up at 20 and 40 particles across: dynamic or adami walls, the paper's
#     stress (16) or Morris' laminar viscosity; the RMS error over the channel / the steady peak,
#     and the centre velocity / the series', at t = 0.1, 0.5, 1 s;
#   - the hydrostatic tank at 20 and 40 across to t = 2 s, with a sensor over the whole floor:
#     the pressure error, and the floor's load against the water's weight (mean over 0.5 - 2 s);
#     and damped from the start to t = 1 s (start_damping), by kernel, h / dp, c0 and walls;
#   - the default dam break to t = 1 s with each model: the front against Martin & Moyce, the
#     stability measures, sensors on the far wall, wall time; spray thrown over the walls is
#     removed and counted (domain.escaped: remove_splashes), fluid through a wall stops the run.
#   [BUILD=build] [OUT=out/walls] scripts/compare_walls.sh
set -euo pipefail
cd "$(dirname "$0")/.."
sph="${BUILD:-build}/apps/sph/sph"
out=${OUT:-out/walls}
mkdir -p "$out"
run() {
  local name=$1 scene=$2
  shift 2
  if [ -f "$out/$name/summary.json" ]; then return; fi
  echo "== $name" >&2
  "$sph" run "$scene" --threads 1 --quiet --overwrite --out "$out/$name" --set vtk=off "$@" > "$out/$name.log" 2>&1 || true
}
models=("dynamic stress" "adami stress" "dynamic morris" "adami morris")
for flow in poiseuille couette; do
  echo "| $flow: walls | viscous form | across | t = 0.1 s: RMS / peak, centre / series | t = 0.5 s | t = 1 s |"
  echo "|---|---|---|---|---|---|"
  for m in "${models[@]}"; do
    set -- $m
    for r in 20 40; do
      run "${flow}_$1_$2_$r" $flow --set resolution=$r --set wall_model=$1 --set viscous_form=$2
      awk -F, -v w=$1 -v f=$2 -v r=$r 'NR == 1 {printf "| %s | %s | %s ", w, f, r}
        function at(x) {return NR > 1 && $1 - x < 1e-9 && x - $1 < 1e-9}
        at(0.1) || at(0.5) || at(1) {printf "| %.4f, %.3f ", $7, $8 / $9} END {print "|"}' \
        "$out/${flow}_$1_$2_$r/diagnostics.csv"
    done
  done
  echo
done
floor='probes=[{name: floor, sensor: [[0, 0], [W, 0]]}]'
echo "| walls | viscous form | across | pressure error t = 0.5 s | t = 2 s | largest speed / sqrt(gH) | floor load / weight, t = 0 | mean over 0.5 - 2 s |"
echo "|---|---|---|---|---|---|---|---|"
for m in "dynamic stress" "adami morris"; do
  set -- $m
  for r in 20 40; do
    name="hydrostatic_$1_$2_$r"
    run "$name" hydrostatic --set resolution=$r --set wall_model=$1 --set viscous_form=$2 --set "$floor"
    # The weight per unit width: rho0 g H of the scene (rho0 = 1000, g = 9.81, H = 0.4).
    paste -d, "$out/$name/diagnostics.csv" "$out/$name/probes.csv" | awk -F, -v w=$1 -v f=$2 -v r=$r '
      NR == 1 {for (k = 1; k <= NF; ++k) col[$k] = k; next}
      {t = $1; if (t + 0 == 0) first = $(col["floor"]); if (t >= 0.5) {sum += $(col["floor"]); n++}
       if ($(col["max_speed_over_sqrt_gH"]) > vmax) vmax = $(col["max_speed_over_sqrt_gH"])
       if (t - 0.5 < 1e-9 && 0.5 - t < 1e-9) e05 = $(col["pressure_error_l2"]); e2 = $(col["pressure_error_l2"])}
      END {weight = 1000 * 9.81 * 0.4; printf "| %s | %s | %s | %.4f | %.4f | %.4f | %.5f | %.4f |\n", w, f, r, e05, e2, vmax, first / weight, sum / n / weight}'
  done
done
echo
# Damped from the start, the tank settles into the discretisation's own equilibrium: its error
# without the noise of the lattice's rearrangement.
echo "| damped from the start, at t = 1 s: kernel | h / dp | c0 / sqrt(gH) | walls | across | pressure error | floor load / weight | speed / sqrt(gH) |"
echo "|---|---|---|---|---|---|---|---|"
for c in "gaussian 1.3 20 dynamic 20" "gaussian 1.3 20 dynamic 40" "gaussian 1.5 20 dynamic 20" "gaussian 1.5 20 dynamic 40" \
         "gaussian 1.3 40 dynamic 20" "wendland 1.3 20 dynamic 20" "wendland 1.3 20 dynamic 40" "wendland 2.0 20 dynamic 20" \
         "gaussian 1.3 20 adami 20"; do
  set -- $c
  name="hydrostatic_damped_$1_$2_$3_$4_$5"
  form=stress; [ "$4" = adami ] && form=morris
  run "$name" hydrostatic --set resolution=$5 --set kernel=$1 --set h_over_dp=$2 --set "c0=$3*sqrt(g*H)" --set wall_model=$4 \
    --set viscous_form=$form --set end_time=1 --set 'start_damping={until: 1, time_scale: 0.02}' --set "$floor"
  paste -d, "$out/$name/diagnostics.csv" "$out/$name/probes.csv" | awk -F, -v c="$c" '
    NR == 1 {for (k = 1; k <= NF; ++k) col[$k] = k; next}
    {e = $(col["pressure_error_l2"]); f = $(col["floor"]); v = $(col["max_speed_over_sqrt_gH"])}
    END {split(c, w, " "); printf "| %s | %s | %s | %s | %s | %.4f | %.4f | %.1e |\n", w[1], w[2], w[3], w[4], w[5], e, f / (1000 * 9.81 * 0.4), v}'
done
echo
sensors='probes=[{name: sensor_0.1L, sensor: [[tank_length, 0.05*L], [tank_length, 0.15*L]]}, {name: sensor_0.3L, sensor: [[tank_length, 0.25*L], [tank_length, 0.35*L]]}]'
echo "| walls | viscous form | front RMS / L | after the best delay (delay) | height RMS | ran | far wall 0.1 L: largest reading / rho g 2L, at t sqrt(g/L) | wall s (1 thread) |"
echo "|---|---|---|---|---|---|---|---|"
for m in "dynamic stress" "adami stress" "adami morris"; do
  set -- $m
  name="dam_break_$1_$2"
  run "$name" dam_break --set wall_model=$1 --set viscous_form=$2 --set "$sensors" --set output_interval=0.002 \
    --set domain.escaped=remove_splashes
  python3 - "$out/$name" "$1" "$2" <<'PY'
import csv, json, math, sys
folder, walls, form = sys.argv[1:]
s = json.load(open(folder + "/summary.json"))
v = s["validation"]
rows = list(csv.DictReader(open(folder + "/probes.csv")))
import re
L = float(re.search(r"^  L: ([0-9.eE+-]+)", open(folder + "/scene_as_run.yaml").read(), re.M).group(1))  # the column's width
g, rho = 9.81, 1000.0  # the column's height is 2L
peak = max(rows, key=lambda r: float(r["sensor_0.1L"]))
stop = "to t = %.3f s: %s" % (s["sim_time"], s["diagnosis"].split(": ", 2)[-1]) if s["status"] != "done" else "t = 1 s"
stop += ", %d thrown over the walls" % s["removed_escaped"]
print("| %s | %s | %.4f | %.4f (%.3f) | %.4f | %s | %.2f at %.2f | %.1f |" % (walls, form, v["front_vs_T"]["rms"],
      v["front_vs_T_best_delay"]["rms"], v["front_vs_T_best_delay"]["delay"], v["height_vs_tau"]["rms"], stop,
      float(peak["sensor_0.1L"]) / (rho * g * 2 * L), float(peak["t"]) * math.sqrt(g / L), s["wall_seconds"]))
PY
done
