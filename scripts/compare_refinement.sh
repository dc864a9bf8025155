#!/usr/bin/env bash
# The dam break with a refinement zone (the lower part of the column and the floor ahead,
# y < L/2), against the unrefined run with the same starting particles and against an unrefined
# run with about as many particles as the refined one ends with (12800), to t = 0.3 s (the whole
# Martin & Moyce front table); one run after another, into out/refinement/<name>.
#   BUILD=build scripts/compare_refinement.sh [key=value ...]
set -euo pipefail
cd "$(dirname "$0")/.."
sph="${BUILD:-build}/apps/sph/sph"
out=out/refinement
mkdir -p "$out"
zone="refinement.zones=[{rectangle: [0, 0, 4*L, L/2]}]"
run() {
  local name=$1
  shift
  if [ -f "$out/$name/summary.json" ]; then echo "$name: done before, kept"; return; fi
  echo "== $name"
  "$sph" run dam_break --quiet --out "$out/$name" --set vtk=off --set end_time=0.3 "$@" || true
}
extra=()
for s in "$@"; do extra+=(--set "$s"); done
run unrefined_3200 "${extra[@]}"
run refined --set "$zone" "${extra[@]}"
run refined_merging --set "$zone" --set refinement.merge=on "${extra[@]}"
run unrefined_12800 --set resolution=80 "${extra[@]}"
"$sph" compare "$out/unrefined_3200" "$out/refined" "$out/refined_merging" "$out/unrefined_12800"
