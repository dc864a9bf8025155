#!/usr/bin/env bash
# Runs every built-in scene for a short while with two builds of sph and compares what they wrote:
# diagnostics.csv, probes.csv, the analysis' table, every frame and the .pvd, the movie, and
# summary.json but for its timing. For a change that must not change an answer (a refactoring):
#   scripts/same_outputs.sh OLD_SPH NEW_SPH [WORK_DIR]
# Exit 0 when every file is byte for byte the same.
set -euo pipefail
old=$1 new=$2 work=${3:-$(mktemp -d)}
# One run a line, its arguments separated by '|'.
runs=(
  "dam_break|--set|end_time=0.15|--set|movie=on|--set|pictures=[0.1]"
  "dam_break_paper|--set|end_time=0.1"
  "dam_break|--set|end_time=0.08|--set|resolution=20|--set|integrator=leapfrog|--set|smoothing_length=rate|--set|refinement.zones=[{rectangle: [0, 0, 0.146, 0.08]}]|--set|refinement.merge=on|--set|refinement.velocity_gradient=15"
  "tank_drain|--set|end_time=0.03|--set|resolution=80"
  "taylor_green|--set|end_time=0.05"
  "hydrostatic|--set|end_time=0.05"
  "poiseuille|--set|end_time=0.05"
)
differ=0
for k in "${!runs[@]}"; do
  IFS='|' read -r -a args <<<"${runs[$k]}"
  for build in old new; do
    sph=$old; [ "$build" = new ] && sph=$new
    rm -rf "$work/$build/$k"
    "$sph" run "${args[@]}" --quiet --threads 2 --out "$work/$build/$k" 2>/dev/null || true
  done
  compared=0
  for f in "$work/old/$k"/*; do
    name=$(basename "$f")
    case "$name" in
      *.csv|*.vtp|*.pvd|*.gif)
        compared=$((compared + 1))
        cmp -s "$f" "$work/new/$k/$name" || { echo "differs: ${args[0]} run $k: $name"; differ=1; } ;;
      summary.json)
        compared=$((compared + 1))
        python3 - "$f" "$work/new/$k/$name" <<'PY' || { echo "differs: ${args[0]} run $k: summary.json"; differ=1; }
import json, sys
timing = {"wall_seconds", "cpu_seconds", "neighbour_searches", "neighbour_skin", "particle_steps_per_second", "threads", "time_shares", "steps_on_one_thread",
          "steps_on_all_threads", "thread_changes", "checkpoints", "resumed_at"}
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for s in (a, b):
    for key in timing: s.pop(key, None)
if a != b:
    for key in sorted(set(a) | set(b)):
        if a.get(key) != b.get(key): print("  " + key + ":", a.get(key), "->", b.get(key))
    sys.exit(1)
PY
        ;;
    esac
  done
  echo "${args[*]}: $compared files compared"
done
exit "$differ"
