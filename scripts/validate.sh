#!/usr/bin/env bash
# The validation suite (CTest label `validation`, not in the default test run): reruns what the
# reports' numbers come from and checks each against its stated value and tolerance in one table.
# About three and three-quarter hours on 2 cores:
#   - the paper's Fig. 3 study at 3200 fluid particles: cubic + leapfrog, Gaussian + leapfrog,
#     Gaussian + Verlet, to t = 1 s;
#   - the dam break at 1x, 4x and 16x the particles (3200, 12800, 51200) against Martin & Moyce, to
#     t = 0.3 s: the whole front table (T <= 3.33) and the height table to tau = 2.5, in the paper's
#     configuration (dam_break_paper) and in the default's (dam_break: Wendland, delta-SPH, shifting);
#   - the analytic benchmarks (Taylor-Green, hydrostatic, Poiseuille) at two resolutions, the
#     hydrostatic tank also with artificial viscosity 0.01;
#   (these two at a time on one thread each, about an hour and a half), then
#   - the convergence studies (docs/studies/convergence_*.yaml: the candidates' observed orders on
#     the elliptical drop, the Taylor-Green vortex, Poiseuille's start-up and the dam break against
#     its finest run, each run timed three times; about an hour, on all threads), and the default's
#     study at 3200 fluid particles (docs/studies/default.yaml, stability.md; 12 minutes), and
#   - the time bins' tables of refinement.md (scripts/compare_time_bins.sh, under leapfrog and under
#     Verlet, and scripts/compare_tank_time_bins.sh into OUT/time_bins, OUT/time_bins_verlet and
#     OUT/tank_time_bins, on 2 threads; 35 minutes), and
#   - the wall models' tables of validation.md (scripts/compare_walls.sh into OUT/walls, its
#     tables into OUT/walls.md; one thread, 50 minutes), and
#   - the channel's twenty flow-through times (scripts/channel_long.sh into OUT/channel_long, its
#     table OUT/channel_long/table.md; one thread, 11 minutes).
# Then tabulates the runs (sph compare) into OUT/*.md, plots the dam breaks, and checks every row
# of scripts/validation_rows.tsv (scripts/validation_table.py: OUT/validation_table.md, printed;
# the exit status is 1 when a row is outside its tolerance or was not run).
# A run whose summary.json exists is kept (delete its folder to redo it); a study skips what it
# finished.
#   scripts/validate.sh [OUT=out/validation]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/validation}
sph=$(pwd)/build/apps/sph/sph
[ -x "$sph" ] || { scripts/install-deps.sh; cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSPH_MPI=ON; cmake --build build -j "$(nproc)"; }
mkdir -p "$out"

# The longest first, so that the other slot works through the rest meanwhile.
runs=(
  "dam_break_51200 dam_break_paper --set resolution=160 --set end_time=0.3 --set output_interval=0.005"
  "dam_break_default_51200 dam_break --set resolution=160 --set end_time=0.3 --set output_interval=0.005"
  "fig3_cubic_leapfrog dam_break_paper --set kernel=cubic --set integrator=leapfrog"
  "fig3_gaussian_leapfrog dam_break_paper --set kernel=gaussian --set integrator=leapfrog"
  "fig3_gaussian_verlet dam_break_paper --set kernel=gaussian --set integrator=verlet"
  "dam_break_3200 dam_break_paper --set end_time=0.3 --set output_interval=0.005"
  "dam_break_12800 dam_break_paper --set resolution=80 --set end_time=0.3 --set output_interval=0.005"
  "dam_break_default_3200 dam_break --set end_time=0.3 --set output_interval=0.005"
  "dam_break_default_12800 dam_break --set resolution=80 --set end_time=0.3 --set output_interval=0.005"
  "taylor_green_50 taylor_green --set resolution=50"
  "taylor_green_100 taylor_green --set resolution=100"
  "taylor_green_50_shifting taylor_green --set resolution=50 --set shifting=on"
  "taylor_green_100_shifting taylor_green --set resolution=100 --set shifting=on"
  "taylor_green_50_background taylor_green --set resolution=50 --set background_pressure=1e4"
  "hydrostatic_20 hydrostatic --set resolution=20"
  "hydrostatic_40 hydrostatic --set resolution=40"
  "hydrostatic_20_av hydrostatic --set resolution=20 --set artificial_viscosity=0.01"
  "hydrostatic_40_av hydrostatic --set resolution=40 --set artificial_viscosity=0.01"
  "elliptical_drop_40_default elliptical_drop --set resolution=40 --set kernel=wendland --set density_diffusion=on --set shifting=on"
  "elliptical_drop_40_c0x2 elliptical_drop --set resolution=40 --set kernel=wendland --set density_diffusion=on --set shifting=on --set c0=2800"
  "elliptical_drop_40_c0x4 elliptical_drop --set resolution=40 --set kernel=wendland --set density_diffusion=on --set shifting=on --set c0=5600"
  "poiseuille_20 poiseuille --set resolution=20"
  "poiseuille_40 poiseuille --set resolution=40"
)
printf '%s\n' "${runs[@]}" | xargs -P 2 -I{} bash -c 'set -- {}; name=$1; shift; grep -qs "\"status\" : \"\(done\|stopped\)\"" '"$out"'/$name/summary.json && exit 0; '"$sph"' run "$@" --threads 1 --quiet --overwrite --out '"$out"'/$name > '"$out"'/$name.log 2>&1 || true; echo "done: $name"'

(
  cd "$out"
  fig3="fig3_cubic_leapfrog fig3_gaussian_leapfrog fig3_gaussian_verlet"
  "$sph" compare $fig3 --picture pressure_t0.400.png --out fig3_t0.4.png > fig3.md
  # cubic + leapfrog throws its spray over the back wall before t = 0.8 s and stops there
  "$sph" compare fig3_gaussian_leapfrog fig3_gaussian_verlet --picture pressure_t0.800.png --out fig3_t0.8.png > /dev/null
  "$sph" compare dam_break_3200 dam_break_12800 dam_break_51200 > dam_break_resolution.md
  "$sph" compare dam_break_default_3200 dam_break_default_12800 dam_break_default_51200 > dam_break_default_resolution.md
  "$sph" compare taylor_green_50 taylor_green_100 hydrostatic_20 hydrostatic_40 hydrostatic_20_av hydrostatic_40_av poiseuille_20 poiseuille_40 > benchmarks.md
)
scripts/plot_dam_break.sh "$out/dam_break_3200" "$out/dam_break_12800" "$out/dam_break_51200"
for study in convergence_elliptical_drop convergence_taylor_green convergence_poiseuille convergence_dam_break default; do
  "$sph" study "docs/studies/$study.yaml" --out "$out/studies/$study" > "$out/$study.log" 2>&1 ||
    echo "the study $study failed: $out/$study.log"
done
for bins in time_bins tank_time_bins; do
  OUT="$out/$bins" "scripts/compare_$bins.sh" > "$out/$bins.log" 2>&1 || echo "scripts/compare_$bins.sh failed: $out/$bins.log"
done
OUT="$out/walls" scripts/compare_walls.sh > "$out/walls.md" 2> "$out/walls.log" || echo "scripts/compare_walls.sh failed: $out/walls.log"
INTEGRATOR=verlet OUT="$out/time_bins_verlet" scripts/compare_time_bins.sh > "$out/time_bins_verlet.log" 2>&1 ||
  echo "INTEGRATOR=verlet scripts/compare_time_bins.sh failed: $out/time_bins_verlet.log"
OMP_NUM_THREADS=1 OUT="$out/channel_long" scripts/channel_long.sh > "$out/channel_long.log" 2>&1 ||
  echo "scripts/channel_long.sh failed: $out/channel_long.log"
echo "validation tables: $out/fig3.md, $out/dam_break_resolution.md, $out/dam_break_default_resolution.md, $out/benchmarks.md, $out/studies/*/"
scripts/validation_table.py "$out"
