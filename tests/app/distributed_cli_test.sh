#!/usr/bin/env bash
# The run over processes as a user starts it: mpirun -np 2 sph run dam_break writes one output, the
# serial run's numbers to round-off, and so do the tank drain through its outlet (refined too) and
# the channel through its inlet and outlet (what crossed each counted as serially), and a refined run in
# time bins; a command that does not run over processes is refused by name; a paused run resumes at
# as many processes, or alone.
# Usage: distributed_cli_test.sh PATH_TO_SPH MPIEXEC
set -uo pipefail
sph=$1 mpiexec=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
two=("$mpiexec" -np 2 --oversubscribe)
short=(--set resolution=20 --set end_time=0.03 --set pictures=[] --set movie=off --quiet --threads 1)

"$sph" run dam_break "${short[@]}" --out "$work/serial" 2>"$work/serial.err" || fail "the serial run: $(tail -3 "$work/serial.err")"
"${two[@]}" "$sph" run dam_break "${short[@]}" --out "$work/two" 2>"$work/two.err" || fail "the run over two processes: $(tail -3 "$work/two.err")"
[ "$(grep -c '^sph: done' "$work/two.err")" -eq 1 ] || fail "two processes, not one, reported: $(cat "$work/two.err")"
grep -q '"processes"' "$work/two/summary.json" || fail "summary.json says nothing of the processes"
compare_rows() {
  python3 - "$1" "$2" <<'PY'
import csv, sys
a, b = (list(csv.reader(open(p))) for p in sys.argv[1:3])
assert a[0] == b[0] and len(a) == len(b), "other columns or rows"
def number(text):
    try:
        return float(text)
    except ValueError:
        return None
scale = [max((abs(number(r[k]) or 0.0) for r in a[1:]), default=0.0) for k in range(len(a[0]))]
for ra, rb in zip(a[1:], b[1:]):
    for k, (name, x, y) in enumerate(zip(a[0], ra, rb)):
        if number(x) is None:
            assert x == y, name
            continue
        assert abs(number(x) - number(y)) <= 1e-9 * max(scale[k], 1e-300), f"{name}: {x} against {y}"
PY
}
# Every number of every row, the serial run's to 1e-9 of its column's largest (the sums' order
# differs: a measure of round-off size, the density noise at rest, differs in its own size).
compare_rows "$work/serial/diagnostics.csv" "$work/two/diagnostics.csv" || fail "diagnostics.csv differs from the serial run's"
tank=(--set resolution=60 --set end_time=0.04 --set pictures=[] --set vtk=off --quiet --threads 1)
"$sph" run tank_drain "${tank[@]}" --out "$work/tank1" 2>/dev/null || fail "the serial tank drain"
"${two[@]}" "$sph" run tank_drain "${tank[@]}" --out "$work/tank2" 2>"$work/tank2.err" || fail "the tank drain over two processes: $(tail -3 "$work/tank2.err")"
compare_rows "$work/tank1/diagnostics.csv" "$work/tank2/diagnostics.csv" || fail "the tank drain's diagnostics.csv differs from the serial run's"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['removed_at_outlets'] > 0, s['removed_at_outlets']" "$work/tank2/summary.json" ||
  fail "the tank drain over two processes drained nothing"

# Refined near the plate and the drain: each split and merge counted once, over both processes.
refined=("${tank[@]}" --set "refinement={near: [{wall: plate, distance: 0.01}, {outlet: drain, distance: 0.01}], merge: on}")
"$sph" run tank_drain "${refined[@]}" --out "$work/refined1" 2>/dev/null || fail "the serial refined tank drain"
"${two[@]}" "$sph" run tank_drain "${refined[@]}" --out "$work/refined2" 2>"$work/refined2.err" || fail "the refined tank drain over two processes: $(tail -3 "$work/refined2.err")"
python3 - "$work/refined1/summary.json" "$work/refined2/summary.json" <<'PY' || fail "the refined tank drain over two processes did not count what the serial run did"
import json, sys
one, two = (json.load(open(f)) for f in sys.argv[1:])
assert one["refinement"]["split_particles"] > 0, one["refinement"]
assert one["refinement"] == two["refinement"], (one["refinement"], two["refinement"])
assert one["removed_at_outlets"] == two["removed_at_outlets"] and one["steps"] == two["steps"]
PY
channel=(--set resolution=10 --set c0=10*U --set end_time=1.0 --set pictures=[] --set vtk=off --quiet --threads 1)
"$sph" run channel "${channel[@]}" --out "$work/channel1" 2>/dev/null || fail "the serial channel"
"${two[@]}" "$sph" run channel "${channel[@]}" --out "$work/channel2" 2>"$work/channel2.err" || fail "the channel over two processes: $(tail -3 "$work/channel2.err")"
compare_rows "$work/channel1/diagnostics.csv" "$work/channel2/diagnostics.csv" || fail "the channel's diagnostics.csv differs from the serial run's"
python3 - "$work/channel1/summary.json" "$work/channel2/summary.json" <<'PY' || fail "the channel's openings over two processes did not count what the serial run's did"
import json, sys
one, two = (json.load(open(f))["openings"] for f in sys.argv[1:])
assert one["inlet"]["particles_in"] > 0 and one["outlet"]["particles_out"] > 0, one
for name in one:
    for key in ("particles_in", "particles_out"):
        assert one[name][key] == two[name][key], (name, key, one[name][key], two[name][key])
    for key in ("mass_in", "mass_out"):
        assert abs(one[name][key] - two[name][key]) <= 1e-12 * max(1.0, one[name][key]), (name, key)
PY
# Time bins over a refined zone: the same coarse steps and sub-steps, each particle evaluated as often.
bins=("${short[@]}" --set end_time=0.02 --set integrator=leapfrog --set time_bins=on --set refinement.transition=4
  --set "refinement.zones=[{rectangle: [0, 0, 0.6, 0.146]}]")
"$sph" run dam_break "${bins[@]}" --out "$work/bins1" 2>/dev/null || fail "the serial run in time bins"
"${two[@]}" "$sph" run dam_break "${bins[@]}" --out "$work/bins2" 2>"$work/bins2.err" || fail "time bins over two processes: $(tail -3 "$work/bins2.err")"
compare_rows "$work/bins1/diagnostics.csv" "$work/bins2/diagnostics.csv" || fail "the run in time bins differs from the serial run's"
python3 - "$work/bins1/summary.json" "$work/bins2/summary.json" <<'PY' || fail "time bins over two processes did not step as the serial run"
import json, sys
one, two = (json.load(open(f)) for f in sys.argv[1:])
assert one["time_bins"]["sub_steps"] > one["steps"], one["time_bins"]
assert one["time_bins"] == two["time_bins"] and one["steps"] == two["steps"], (one["time_bins"], two["time_bins"])
PY
"${two[@]}" "$sph" check dam_break >/dev/null 2>"$work/check.err"
[ $? -ne 0 ] && grep -q "only sph run and sph resume run over processes" "$work/check.err" || fail "sph check over processes was not refused"

"${two[@]}" "$sph" run dam_break "${short[@]}" --stop-at 0.012 --out "$work/paused" 2>/dev/null || fail "the paused run"
"${two[@]}" "$sph" resume "$work/paused" --quiet --threads 1 2>"$work/resume.err" || fail "the resumed run: $(tail -3 "$work/resume.err")"
cmp -s "$work/two/diagnostics.csv" "$work/paused/diagnostics.csv" || fail "the resumed run's diagnostics.csv is not the run's in one go"
"${two[@]}" "$sph" run tank_drain "${tank[@]}" --stop-at 0.02 --out "$work/tank_paused" 2>/dev/null || fail "the paused tank drain"
"${two[@]}" "$sph" resume "$work/tank_paused" --quiet --threads 1 2>"$work/tank_resume.err" || fail "the resumed tank drain: $(tail -3 "$work/tank_resume.err")"
cmp -s "$work/tank2/diagnostics.csv" "$work/tank_paused/diagnostics.csv" || fail "the resumed tank drain's diagnostics.csv (its drained mass among them) is not the run's in one go"
# Resumed alone, a checkpoint of two processes continues serially with the whole run's counts (the
# drained mass of both processes' outlets), to round-off.
"${two[@]}" "$sph" run tank_drain "${tank[@]}" --stop-at 0.02 --out "$work/tank_alone" 2>/dev/null || fail "the paused tank drain"
"$sph" resume "$work/tank_alone" --quiet --threads 1 2>"$work/tank_alone.err" || fail "the tank drain resumed alone: $(tail -3 "$work/tank_alone.err")"
compare_rows "$work/tank1/diagnostics.csv" "$work/tank_alone/diagnostics.csv" || fail "the tank drain resumed alone is not the serial run"
python3 -c "import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); assert a['removed_at_outlets'] == b['removed_at_outlets'], (a['removed_at_outlets'], b['removed_at_outlets'])" \
  "$work/tank1/summary.json" "$work/tank_alone/summary.json" || fail "the tank drain resumed alone lost what the other process drained"
"$mpiexec" -np 3 --oversubscribe "$sph" run dam_break "${short[@]}" --stop-at 0.012 --out "$work/paused3" 2>/dev/null
"${two[@]}" "$sph" resume "$work/paused3" --quiet 2>"$work/resume3.err"
[ $? -eq 2 ] && grep -q "a run of 3 processes, resumed with 2" "$work/resume3.err" || fail "a checkpoint of 3 processes resumed with 2: $(tail -2 "$work/resume3.err")"

[ "$failures" -eq 0 ] && echo "distributed_cli_test: all passed"
exit $((failures > 0))
