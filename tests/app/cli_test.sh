#!/usr/bin/env bash
# The command line as a user meets it (issue 13's hostile inputs): exit codes and messages of
# the real binary. Usage: cli_test.sh PATH_TO_SPH
set -uo pipefail
sph=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect RC TEXT COMMAND...: the command exits with RC and its stderr holds TEXT.
expect() {
  local rc=$1 text=$2
  shift 2
  "$@" >"$work/stdout" 2>"$work/stderr"
  local got=$?
  if [ "$got" -ne "$rc" ] || { [ -n "$text" ] && ! grep -qF -- "$text" "$work/stderr"; }; then
    echo "FAIL: $* -> exit $got (expected $rc), stderr:" >&2
    sed 's/^/    /' "$work/stderr" | tail -5 >&2
    echo "    (expected to contain: $text)" >&2
    failures=$((failures + 1))
  fi
}

small=(--set resolution=10 --set vtk=off --quiet)

echo "hello" >"$work/scalar.yaml"
expect 2 "a scene is a mapping of keys" "$sph" run "$work/scalar.yaml" --out "$work/o1"
printf 'name: /tmp/elsewhere\ndp: 0.01\nc0: 10\nfluid:\n  - rectangle: [0, 0, 0.1, 0.1]\n' >"$work/path_name.yaml"
expect 2 "'name': must be a plain name" "$sph" run "$work/path_name.yaml"
expect 2 "L = -1 (--set)" "$sph" run dam_break --set L=-1 --out "$work/o2"
printf 'name: twice\ndp: 0.01\nc0: 10\nc0: 20\nfluid:\n  - rectangle: [0, 0, 0.1, 0.1]\n' >"$work/twice.yaml"
expect 2 "twice.yaml:4: 'c0' is given twice (first on line 3)" "$sph" run "$work/twice.yaml" --out "$work/o3"
expect 0 "" "$sph" check dam_break
grep -q "is valid" "$work/stdout" && grep -q "first dt:" "$work/stdout" || { echo "FAIL: sph check prints no report" >&2; failures=$((failures + 1)); }
expect 2 "'dp': the run would need about" "$sph" check dam_break --set resolution=1e5
expect 2 "'output_interval': the output would take" "$sph" run dam_break --set resolution=100 --disk-budget 0.001 --out "$work/o4"
[ -e "$work/o4" ] && { echo "FAIL: a refused run made its output folder" >&2; failures=$((failures + 1)); }
expect 0 "nothing compared" "$sph" run dam_break "${small[@]}" --set end_time=0.01 --out "$work/short"

# SIGTERM: a clean stop, exit 128 + 15, the summary says interrupted; sph compare says so too.
"$sph" run dam_break "${small[@]}" --set end_time=100 --out "$work/term" 2>/dev/null &
pid=$!
for _ in $(seq 100); do [ -s "$work/term/diagnostics.csv" ] && break; sleep 0.1; done
sleep 0.5
kill -TERM "$pid"
wait "$pid"
rc=$?
if [ "$rc" -ne 143 ] || ! grep -q '"interrupted" : true' "$work/term/summary.json"; then
  echo "FAIL: SIGTERM -> exit $rc (expected 143) or no interrupted summary" >&2
  failures=$((failures + 1))
fi
"$sph" compare "$work/term" >"$work/table.md" 2>&1
grep -q "interrupted at t = " "$work/table.md" || { echo "FAIL: sph compare does not say the run was interrupted" >&2; cat "$work/table.md" >&2; failures=$((failures + 1)); }

[ "$failures" -eq 0 ] && echo "cli_test: all passed"
exit "$failures"
