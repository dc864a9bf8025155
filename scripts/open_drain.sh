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
#                                            level against Torricelli's law (torricelli_jet: the zone
#                                            below the floor, the jet falling free to it)
# Each prints its table row(s). [BUILD=build] selects the build; a case already run is rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
sph="${BUILD:-build}/apps/sph/sph"
zone="outlet: [W/2 - hole/2, -4*dp, W/2 + hole/2, 0], flow: -y"
velocity="velocity: [0, '-V*min(t/ramp, 1)']"
best=(--set kernel=wendland --set smoothing_length=fixed --set density_diffusion=on --set shifting=on --set vtk=off
      --set 'pictures=[]' --set 'outlets=[]')

run() {  # run OUT SCENE ARGS...: one run; one that stops unstable still has its table
  local out="$1" scene="$2"
  shift 2
  "$sph" run "$scene" --quiet --overwrite --out "$out" "${best[@]}" "$@" || true
}

case "${1:-}" in
  paper)
    res="${2:?resolution}"
    out="out/open_drain/paper_$res"
    run "$out" tank_drain --set resolution="$res" --set end_time=4 --set "open_boundaries=[{name: drain, $zone, $velocity}]"
    python3 scripts/open_drain_table.py rate "$out" ;;
  bare)
    shift
    outs=()
    for V in "$@"; do
      outs+=("out/open_drain/bare_V$V")
      run "${outs[-1]}" docs/examples/tank_bare_drain.yaml --set resolution=120 --set V="$V" --set end_time=4 \
        --set "open_boundaries=[{name: drain, $zone, $velocity}]"
    done
    python3 scripts/open_drain_table.py critical "${outs[@]}" ;;
  torricelli | torricelli_jet)
    # torricelli: the zone in the slot, its pressure zero at the floor's plane; torricelli_jet: the
    # zone twice the slot's width and two widths below the floor, the jet falling free to it.
    res="${2:?resolution}"
    out="out/open_drain/${1}_$res"
    if [ "$1" = torricelli ]; then where=(--set "open_boundaries=[{name: drain, $zone, pressure: 0}]")
    else where=(--set "domain={box: [-0.01, -0.06, 0.25, 0.1]}"
                --set "open_boundaries=[{name: drain, outlet: [W/2 - hole, -2*hole - 4*dp, W/2 + hole, -2*hole], flow: -y, pressure: 0}]"); fi
    run "$out" docs/examples/tank_bare_drain.yaml --set resolution="$res" --set end_time=1.5 --set 'analysis=none' "${where[@]}"
    python3 scripts/open_drain_table.py torricelli "$out" ;;
  *)
    sed -n '2,13p' "$0"
    exit 2 ;;
esac
