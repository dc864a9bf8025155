#!/usr/bin/env bash
# The thread governor against competing processes: the default dam break to t = 0.6 s on up to 2
# threads, with COMPETITORS CPU-bound processes at niceness NICE (below 0, as root: ahead of the run
# whenever they want a core) started START seconds after the run and stopped LENGTH seconds later;
# the same with the threads fixed at 2 and at 1. Prints each run's wall time and,
# for the governed run, when it settled on one thread and when back on two (summary.json's
# thread_changes, seconds from the run's start; the competitor's times beside them). Run it with
# nothing else running (about 2 minutes).
#   bench/governor.sh [BUILD_DIR] [START] [LENGTH] [COMPETITORS] [NICE]   (defaults: build 8 16 1 0)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}" start="${2:-8}" length="${3:-16}" competitors="${4:-1}" niceness="${5:-0}"
cmake --build "$build" --target sph -j "$(nproc)" > /dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for mode in governed fixed-2 fixed-1; do
  case $mode in
    governed) threads=(--threads 2) ;;
    fixed-2) threads=(--threads 2 --fixed-threads) ;;
    fixed-1) threads=(--threads 1) ;;
  esac
  pids=()
  for _ in $(seq "$competitors"); do
    (sleep "$start" && exec nice -n "$niceness" timeout "$length" sh -c 'while :; do :; done') &
    pids+=($!)
  done
  "$build/apps/sph/sph" run dam_break "${threads[@]}" --set end_time=0.6 --set vtk=off --set 'pictures=[]' \
    --out "$out/$mode" > "$out/$mode.log" 2>&1 || { cat "$out/$mode.log" >&2; exit 1; }
  wait "${pids[@]}" || true
  python3 - "$out/$mode/summary.json" "$mode" "$start" "$length" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
mode, start, length = sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
line = f"{mode:>8}: {s['wall_seconds']:6.1f} s"
if mode == "governed":
    changes = ", ".join(f"{c['threads']} thread{'s' if c['threads'] > 1 else ''} at {c['seconds']:.1f} s" for c in s.get("thread_changes", []))
    line += f"; competition from {start:g} to {start + length:g} s; settled on {changes or 'two threads throughout'}"
    line += f"; steps on one thread {s.get('steps_on_one_thread', 0)} of {s['steps']}"
print(line)
PY
done
