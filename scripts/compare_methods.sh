#!/usr/bin/env bash
# Runs a built-in scene once with each stability method switched on (and once without), one run
# after another with all threads, into out/methods/<scene>/<method>, and prints sph compare's table.
#   scripts/compare_methods.sh [scene] [key=value ...]      (scene: dam_break_paper, nothing else on, by default)
#   BUILD=build-debug scripts/compare_methods.sh hydrostatic end_time=1
# Finished runs are kept: a second call runs only what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-dam_break_paper}
shift || true
sph="${BUILD:-build}/apps/sph/sph"
out=out/methods/$scene
mkdir -p "$out"
declare -A methods=(
  [none]=""
  [artificial_pressure]="artificial_pressure=on"
  # beta v_max^2 = 5 g H (Monaghan 1994): the built-in scenes take c0 = 20 sqrt(g H), so v_max = c0/10 = 2 sqrt(g H)
  [repulsion]="repulsion.beta=1.25"
  [h_density]="smoothing_length=density"
  [h_mass]="smoothing_length=mass"
  [h_rate]="smoothing_length=rate"
  [akde]="smoothing_length=akde"
  [diffusion_fourtakas]="density_diffusion.form=fourtakas"
  [diffusion_molteni]="density_diffusion.form=molteni"
  [shifting]="shifting=on"
  [shepard]="shepard_filter=on"
)
names=(none artificial_pressure repulsion h_density h_mass h_rate akde diffusion_fourtakas diffusion_molteni shifting shepard)
for name in "${names[@]}"; do
  if [ -f "$out/$name/summary.json" ]; then echo "$name: done before, kept"; continue; fi
  sets=()
  for s in ${methods[$name]} "$@"; do sets+=(--set "$s"); done
  echo "== $name ${methods[$name]}"
  "$sph" run "$scene" --quiet --overwrite --out "$out/$name" --set vtk=off "${sets[@]}" || true
done
runs=()
for name in "${names[@]}"; do runs+=("$out/$name"); done
"$sph" compare "${runs[@]}"
