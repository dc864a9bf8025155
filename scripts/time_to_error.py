#!/usr/bin/env python3
# The Pareto front of a convergence study at one error: for each configuration, the median wall
# time at which its error reaches TARGET, interpolated log-log along its curve over resolution
# between the stable runs that bracket it (a run flagged unstable does not count; "not reached"
# when no stable run gets there; "<=" when its cheapest stable run is already below), fastest
# first, with its ratio to the fastest.
#   scripts/time_to_error.py STUDY_DIR ERROR TARGET
#   e.g. scripts/time_to_error.py out/studies/convergence_taylor_green velocity_error_l2.final 0.01
import csv, math, sys
from collections import OrderedDict

study, error, target = sys.argv[1], sys.argv[2], float(sys.argv[3])
rows = list(csv.DictReader(open(study + "/study.csv")))
axes = [c for c in rows[0] if c not in ("run",)][: list(rows[0]).index("fluid_particles") - 1]
curve_axis = "resolution"
curves = OrderedDict()
for r in rows:
    name = " ".join(r[a] for a in axes if a != curve_axis)
    curves.setdefault(name, []).append(r)

results = []
for name, runs in curves.items():
    points = []
    for r in runs:
        value = r.get("validation." + error, "")
        # A zero is the reference itself (an error against the finest run), no point of the curve.
        if r["stable"] == "1" and value not in ("", "nan") and float(value) != 0.0 and r["wall_seconds"] not in ("", "nan"):
            points.append((float(r["wall_seconds"]), abs(float(value)), r[curve_axis]))
    points.sort()
    reached, bound = None, ""
    for (t0, e0, _), (t1, e1, res1) in zip(points, points[1:]):
        if e0 > target >= e1:  # log-log between the bracketing runs
            w = math.log(target / e0) / math.log(e1 / e0)
            reached = math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
            break
    if reached is None and points and points[0][1] <= target:
        reached, bound = points[0][0], "<= "  # the cheapest stable run already gets there
    best = min((p[1] for p in points), default=float("nan"))
    results.append((reached, name, best, len(points), bound))

results.sort(key=lambda x: (x[0] is None, x[0] or 0.0))
fastest = next((r[0] for r in results if r[0] is not None), None)
print(f"| configuration | wall s to an error of {target:g} in {error} | x the fastest | smallest error of its stable runs | stable runs |")
print("|---|---|---|---|---|")
for reached, name, best, n, bound in results:
    when = f"{bound}{reached:.3g}" if reached is not None else "not reached"
    ratio = f"{reached / fastest:.2f}" if reached is not None else "-"
    print(f"| {name} | {when} | {ratio} | {best:.4g} | {n} |")
