#!/usr/bin/env bash
# The tank's drain as an open boundary's outlet zone instead of the outflow layer
# (docs/reports/tank_drain.md#the-drain-as-an-open-boundary), with the best configuration
# (Wendland, delta-SPH, shifting), into out/open_drain/<case>:
#   scripts/open_drain.sh paper RESOLUTION   the built-in tank (with its plate), the outflow velocity
#                                            V prescribed, the pressure extrapolated, to 0.2 s after
#                                            the gas breaks through (120: 3540 fluid particles, 240: 14160)
#   scripts/open_drain.sh bare V [V ...]     no plate, V prescribed: the level at which gas reaches
#                                            the drain (the critical height) for each V
#   scripts/open_drain.sh torricelli RES     no plate, the pressure at zero: a free discharge, its
#                                            level against Torricelli's law
# Each prints its table row(s). [BUILD=build] selects the build; a case already run is rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
sph="${BUILD:-build}/apps/sph/sph"
zone="outlet: [W/2 - hole/2, -4*dp, W/2 + hole/2, 0], flow: -y"
velocity="velocity: [0, '-V*min(t/ramp, 1)']"
best=(--set kernel=wendland --set smoothing_length=fixed --set density_diffusion=on --set shifting=on --set vtk=off
      --set 'pictures=[]' --set 'outlets=[]')

run() {  # run OUT SCENE ARGS...: one run, its summary's analysis and openings printed
  local out="$1" scene="$2"
  shift 2
  "$sph" run "$scene" --quiet --overwrite --out "$out" "${best[@]}" "$@"
}

case "${1:-}" in
  paper)
    res="${2:?resolution}"
    out="out/open_drain/paper_$res"
    run "$out" tank_drain --set resolution="$res" --set end_time=4 --set "open_boundaries=[{name: drain, $zone, $velocity}]"
    python3 scripts/open_drain_table.py rate "$out" ;;
  bare)
    shift
    for V in "$@"; do
      out="out/open_drain/bare_V$V"
      run "$out" docs/examples/tank_bare_drain.yaml --set resolution=120 --set V="$V" --set end_time=4 \
        --set "open_boundaries=[{name: drain, $zone, $velocity}]"
      python3 scripts/open_drain_table.py critical "$out"
    done ;;
  torricelli)
    res="${2:?resolution}"
    out="out/open_drain/torricelli_$res"
    run "$out" docs/examples/tank_bare_drain.yaml --set resolution="$res" --set end_time=1.5 --set 'analysis=none' \
      --set "open_boundaries=[{name: drain, $zone, pressure: 0}]"
    python3 scripts/open_drain_table.py torricelli "$out" ;;
  *)
    sed -n '2,13p' "$0"
    exit 2 ;;
esac
