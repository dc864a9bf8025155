#!/usr/bin/env python3
# The candidates' observed orders in one table (docs/reports/validation.md, "Error against run
# time"), from the convergence studies' observed_orders.csv and study.csv: per configuration and
# error, the order p (error ~ dp^p over the stable runs; for the dam break against its finest run,
# Richardson's fit) and the error of its finest stable run.
#   scripts/convergence_table.py [STUDIES=out/studies]
import csv, os, sys

studies = sys.argv[1] if len(sys.argv) > 1 else "out/studies"
columns = [  # (study, error, heading)
    ("convergence_elliptical_drop", "semi_minor_axis_error.final", "drop, minor semi-axis"),
    ("convergence_elliptical_drop", "semi_major_axis_error.final", "drop, major semi-axis"),
    ("convergence_taylor_green", "velocity_error_l2.final", "Taylor-Green, L2 velocity"),
    ("convergence_taylor_green", "max_speed_error.final", "Taylor-Green, largest speed"),
    ("convergence_poiseuille", "velocity_error_l2.final", "Poiseuille, RMS velocity"),
    ("convergence_dam_break", "converged.front_rms", "dam break, front vs finest"),
    ("convergence_dam_break", "converged.height_rms", "dam break, height vs finest"),
    ("convergence_dam_break", "converged.far_wall_pressure_rms", "dam break, far-wall p vs finest"),
    ("convergence_dam_break", "front_vs_T_best_delay.rms", "dam break, front vs experiment (delayed)"),
]
cells, configurations = {}, []
for study, error, heading in columns:
    folder = os.path.join(studies, study)
    if not os.path.isfile(os.path.join(folder, "observed_orders.csv")):
        continue
    finest = {}
    for r in csv.DictReader(open(os.path.join(folder, "study.csv"))):
        value = r.get("validation." + error, "")
        if r["stable"] != "1" or value in ("", "nan") or float(value) == 0.0:
            continue
        name = r["configuration"]
        if name not in finest or float(r["fluid_particles"]) > finest[name][0]:
            finest[name] = (float(r["fluid_particles"]), abs(float(value)), r["resolution"])
    for r in csv.DictReader(open(os.path.join(folder, "observed_orders.csv"))):
        if r["error"] != error:
            continue
        name = r["configuration"]
        if name not in configurations:
            configurations.append(name)
        order = f"{float(r['order']):.2f}" if r["order"] else "-"
        best = f"{finest[name][1]:.3g} ({finest[name][2]})" if name in finest else "unstable"
        reference = f", finest's own ~{float(r['reference_error']):.2g}" if r.get("reference_error") else ""
        cells[(name, heading)] = f"p = {order}; {best}{reference}"
headings = [h for s, e, h in columns if any(k[1] == h for k in cells)]
print("| configuration | " + " | ".join(headings) + " |")
print("|---|" + "---|" * len(headings))
for name in configurations:
    print(f"| {name} | " + " | ".join(cells.get((name, h), "") for h in headings) + " |")
print()
print("Each cell: the observed order p over the stable runs; the error of the finest stable run (its resolution).")
