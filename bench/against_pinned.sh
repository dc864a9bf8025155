#!/usr/bin/env bash
# The default dam break to T* = t sqrt(2g/L) = 4.43 (t = 0.3822 s, L = 0.146 m), the performance
# issue's measure of time to solution, with this build and with a pinned build of the code the
# issue was measured on (2816f77), alternating, on 2 threads with the thread count fixed; prints
# each run, the medians and their ratio, and both codes' fronts against Martin & Moyce. The pinned
# code is built once, from this repository's history, in PINNED_DIR. Run it with nothing else
# running (about 2 minutes a pair on the project's machine).
#   bench/against_pinned.sh [BUILD_DIR] [RUNS] [PINNED_DIR]   (defaults: build 3 build-pinned)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}" runs="${2:-3}" pinned="${3:-build-pinned}"
commit=2816f77
cmake --build "$build" --target sph -j "$(nproc)" > /dev/null
if [ ! -x "$pinned/build/apps/sph/sph" ]; then
  git cat-file -e "$commit^{commit}" 2> /dev/null ||
    { echo "against_pinned.sh: commit $commit is not in this clone's history (a shallow clone? git fetch --unshallow)" >&2; exit 1; }
  rm -rf "$pinned" && mkdir -p "$pinned/source"
  git archive "$commit" | tar -x -C "$pinned/source"
  cmake -S "$pinned/source" -B "$pinned/build" -DCMAKE_BUILD_TYPE=Release -DSPH_BUILD_TESTS=OFF \
    -DSPH_BUILD_BENCHMARKS=OFF > /dev/null
  cmake --build "$pinned/build" --target sph -j "$(nproc)" > /dev/null
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for k in $(seq "$runs"); do
  for code in pinned this; do
    sph="$build/apps/sph/sph"
    [ "$code" = pinned ] && sph="$pinned/build/apps/sph/sph"
    "$sph" run dam_break --threads 2 --fixed-threads --set end_time=0.3822 --set vtk=off \
      --set 'pictures=[]' --out "$out/$code.$k" > "$out/$code.$k.log" 2>&1 || { cat "$out/$code.$k.log" >&2; exit 1; }
    python3 - "$out/$code.$k/summary.json" "$code" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
v = s["validation"]["front_vs_T_best_delay"]
print(sys.argv[2], s["wall_seconds"], s["steps"], s["fluid_particles"] + s["wall_particles"], v["rms"])
PY
  done
done > "$out/runs.txt"
python3 - "$out/runs.txt" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    code, wall, steps, particles, front = line.split()
    runs.setdefault(code, []).append(float(wall))
    print(f"{code:>6}: {float(wall):6.2f} s, {steps} steps, {particles} particles, front {float(front):.4f} L RMS after the delay")
pinned, this = (statistics.median(runs[c]) for c in ("pinned", "this"))
print(f"medians of {len(runs['this'])}: pinned {pinned:.2f} s, this {this:.2f} s: this code is {pinned / this:.2f}x as fast")
PY
