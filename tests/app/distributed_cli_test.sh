#!/usr/bin/env bash
# The run over processes as a user starts it: mpirun -np 2 sph run dam_break writes one output, the
# serial run's numbers to round-off, and so does the tank drain through its outlet; a scene that
# does not run over processes yet, and a command that does not, are refused by name; a paused run
# resumes at as many processes.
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
for ra, rb in zip(a[1:], b[1:]):
    for name, x, y in zip(a[0], ra, rb):
        try:
            x, y = float(x), float(y)
        except ValueError:
            assert x == y, name
            continue
        assert abs(x - y) <= 1e-9 * max(abs(x), abs(y), 1e-300), f"{name}: {x} against {y}"
PY
}
# Every number of every row, the serial run's to 1e-9 of its size (the sums' order differs).
compare_rows "$work/serial/diagnostics.csv" "$work/two/diagnostics.csv" || fail "diagnostics.csv differs from the serial run's"
tank=(--set resolution=60 --set end_time=0.04 --set pictures=[] --set vtk=off --quiet --threads 1)
"$sph" run tank_drain "${tank[@]}" --out "$work/tank1" 2>/dev/null || fail "the serial tank drain"
"${two[@]}" "$sph" run tank_drain "${tank[@]}" --out "$work/tank2" 2>"$work/tank2.err" || fail "the tank drain over two processes: $(tail -3 "$work/tank2.err")"
compare_rows "$work/tank1/diagnostics.csv" "$work/tank2/diagnostics.csv" || fail "the tank drain's diagnostics.csv differs from the serial run's"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['removed_at_outlets'] > 0, s['removed_at_outlets']" "$work/tank2/summary.json" ||
  fail "the tank drain over two processes drained nothing"

"${two[@]}" "$sph" run channel --set end_time=0.01 --quiet --out "$work/channel" 2>"$work/channel.err"
[ $? -ne 0 ] && grep -q "does not run over processes yet: openings" "$work/channel.err" || fail "the channel's openings were not refused: $(tail -2 "$work/channel.err")"
"${two[@]}" "$sph" check dam_break >/dev/null 2>"$work/check.err"
[ $? -ne 0 ] && grep -q "only sph run and sph resume run over processes" "$work/check.err" || fail "sph check over processes was not refused"

"${two[@]}" "$sph" run dam_break "${short[@]}" --stop-at 0.012 --out "$work/paused" 2>/dev/null || fail "the paused run"
"${two[@]}" "$sph" resume "$work/paused" --quiet --threads 1 2>"$work/resume.err" || fail "the resumed run: $(tail -3 "$work/resume.err")"
cmp -s "$work/two/diagnostics.csv" "$work/paused/diagnostics.csv" || fail "the resumed run's diagnostics.csv is not the run's in one go"
"${two[@]}" "$sph" run tank_drain "${tank[@]}" --stop-at 0.02 --out "$work/tank_paused" 2>/dev/null || fail "the paused tank drain"
"${two[@]}" "$sph" resume "$work/tank_paused" --quiet --threads 1 2>"$work/tank_resume.err" || fail "the resumed tank drain: $(tail -3 "$work/tank_resume.err")"
cmp -s "$work/tank2/diagnostics.csv" "$work/tank_paused/diagnostics.csv" || fail "the resumed tank drain's diagnostics.csv (its drained mass among them) is not the run's in one go"
"$mpiexec" -np 3 --oversubscribe "$sph" run dam_break "${short[@]}" --stop-at 0.012 --out "$work/paused3" 2>/dev/null
"${two[@]}" "$sph" resume "$work/paused3" --quiet 2>"$work/resume3.err"
[ $? -eq 2 ] && grep -q "a run of 3 processes, resumed with 2" "$work/resume3.err" || fail "a checkpoint of 3 processes resumed with 2: $(tail -2 "$work/resume3.err")"

[ "$failures" -eq 0 ] && echo "distributed_cli_test: all passed"
exit $((failures > 0))
