#!/usr/bin/env python3
"""The rows of docs/reports/tank_drain.md's open-drain tables, from a run of scripts/open_drain.sh.

  open_drain_table.py rate OUT        outflow against rho0 V b, breakthrough, the pressure at the drain
  open_drain_table.py critical OUT    the level at the wall when the gas reaches the bare drain
  open_drain_table.py torricelli OUT  the level history of a free discharge against Torricelli's law
"""
import csv
import json
import math
import sys

RHO0, G, W, HOLE = 1000.0, 9.81, 0.24, 0.02  # the tanks' rho0, g, width and drain (their scene files)


def rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def rate(out):
    s = json.load(open(out + "/summary.json"))
    v = s["validation"]
    starved = f"{v['starved_at']:.2f} s" if "starved_at" in v else "no"
    print(f"{out}: {s['fluid_particles']} fluid, outflow {v['outflow_rate']:.2f} kg/s/m over {v['outflow_rate_from']:.2f} - "
          f"{v['outflow_rate_to']:.2f} s = {v['outflow_rate_over_expected']:.3f} of rho0 V b; while fed "
          f"{v.get('fed_outflow_rate_over_expected', float('nan')):.3f}; starved (pressure at the drain <= 0): {starved}; "
          f"mean pressure at the drain {v['mean_drain_pressure']:.0f} Pa; breakthrough "
          f"{v.get('breakthrough_time', float('nan')):.3f} s, water left {v.get('fluid_volume_fraction_at_breakthrough', float('nan')):.3f}; "
          f"mass out {s['openings']['drain']['mass_out']:.3f} kg/m; wall {s['wall_seconds']:.0f} s")


def critical(out):
    s = json.load(open(out + "/summary.json"))
    v = s["validation"]
    probes = rows(out + "/probes.csv")
    t_b = v.get("breakthrough_time")
    level = next((r["level_at_wall"] for r in probes if t_b is not None and abs(r["t"] - t_b) < 1e-9), float("nan"))
    q = v["outflow_rate"] / RHO0  # the flow the drain carried [m^2/s]
    print(f"{out}: outflow {v['outflow_rate']:.2f} kg/s/m ({v['outflow_rate_over_expected']:.3f} of rho0 V b), q = {q:.5f} m^2/s; "
          f"breakthrough {t_b if t_b is not None else float('nan'):.3f} s at a level of {level * 100:.2f} cm at the wall; "
          f"(q^2/g)^(1/3) = {(q * q / G) ** (1 / 3) * 100:.2f} cm; wall {s['wall_seconds']:.0f} s")


def torricelli(out):
    diagnostics = rows(out + "/diagnostics.csv")
    # The mean level from the water left (the dip over the drain is local); Torricelli's law for a
    # slot of width b in a tank of width W: dh/dt = -C b sqrt(2 g h) / W, so sqrt(h) falls linearly,
    # d sqrt(h)/dt = -C b sqrt(2 g) / (2 W). C from a least-squares line through sqrt(h) over
    # 0.1 - 1.2 s (after the start-up, before the level is a few spacings).
    pts = [(r["t"], math.sqrt(r["mass"] / (RHO0 * W))) for r in diagnostics if 0.1 - 1e-9 <= r["t"] <= 1.2 + 1e-9]
    n = len(pts)
    mt = sum(t for t, _ in pts) / n
    ms = sum(s for _, s in pts) / n
    slope = sum((t - mt) * (s - ms) for t, s in pts) / sum((t - mt) ** 2 for t, _ in pts)
    c = -slope * 2 * W / (HOLE * math.sqrt(2 * G))
    # The level Torricelli's law gives with the 2D slot's contraction C = pi / (pi + 2) = 0.611
    # (von Mises), started from the run's level at 0.1 s.
    k = math.pi / (math.pi + 2) * HOLE * math.sqrt(2 * G) / (2 * W)
    t0, s0 = pts[0]
    worst = max(abs(s * s - (s0 - k * (t - t0)) ** 2) / (s0 - k * (t - t0)) ** 2 for t, s in pts)
    print(f"{out}: fitted C = {c:.3f}; the level against Torricelli with C = 0.611 from 0.1 s: at most {worst * 100:.1f} % off "
          f"over 0.1 - 1.2 s; levels (t, cm):",
          ", ".join(f"{t:.1f} {s * s * 100:.2f}" for t, s in pts if abs(t * 5 - round(t * 5)) < 1e-9))


{"rate": rate, "critical": critical, "torricelli": torricelli}[sys.argv[1]](sys.argv[2].rstrip("/"))
