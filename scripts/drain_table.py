#!/usr/bin/env python3
# The tank drain's outflow over time (docs/reports/tank_drain.md, "The outflow once the head no
# longer drives it"): for each run, at each time, the means over t +- 0.05 s of the level at the
# wall (probe level_at_wall), the outflow layer's fill (layer_fill), the drained rate over
# rho0 V b (the fluid volume's fall; rho0 V b from summary.json), and the discharge coefficient
# C = rate / (rho0 b sqrt(2 g h)) (b the scene's `hole`, g its `g`, h the level).
#   scripts/drain_table.py RUN [RUN ...] [--times 0.1,0.4,0.6,0.8,1.0,1.2]
import csv, json, math, re, sys

args = sys.argv[1:]
times = [0.1, 0.4, 0.6, 0.8, 1.0, 1.2]
if "--times" in args:
    k = args.index("--times")
    times = [float(t) for t in args[k + 1].split(",")]
    del args[k:k + 2]
window = 0.05


def parameter(run, name):
    match = re.search(rf"^  {name}: ([0-9.eE+-]+)\s*$", open(run + "/scene_as_run.yaml").read(), re.M)
    if not match:
        sys.exit(f"{run}/scene_as_run.yaml gives no number for the parameter {name}")
    return float(match.group(1))


def table(file):
    return [{k: float(v) if v not in ("", "nan") else math.nan for k, v in row.items()} for row in csv.DictReader(open(file))]


def mean(rows, column, t):
    values = [r[column] for r in rows if abs(r["t"] - t) <= window + 1e-9 and not math.isnan(r[column])]
    return sum(values) / len(values) if values else math.nan


print("| run | t [s] | level at the wall [mm] | layer fill | drained / rho0 V b | C |")
print("|---|---|---|---|---|---|")
for run in args:
    summary = json.load(open(run + "/summary.json"))
    rho0_V_b = summary["validation"]["expected_rate"]
    rho0 = rho0_V_b / (parameter(run, "V") * parameter(run, "hole"))
    b, g = parameter(run, "hole"), parameter(run, "g")
    diagnostics, probes = table(run + "/diagnostics.csv"), table(run + "/probes.csv")
    for t in times:
        inside = [r for r in diagnostics if abs(r["t"] - t) <= window + 1e-9]
        if len(inside) < 2:
            print(f"| {run} | {t:g} | (not reached) | | | |")
            continue
        rate = rho0 * (inside[0]["fluid_volume"] - inside[-1]["fluid_volume"]) / (inside[-1]["t"] - inside[0]["t"])
        h = mean(probes, "level_at_wall", t)
        fill = mean(diagnostics, "layer_fill", t) if "layer_fill" in diagnostics[0] else math.nan
        C = rate / (rho0 * b * math.sqrt(2 * g * h)) if h > 0 else math.nan
        print(f"| {run} | {t:g} | {1000 * h:.0f} | {fill:.2f} | {rate / rho0_V_b:.2f} | {C:.2f} |")
