#!/usr/bin/env python3
"""The rows of docs/reports/tank_drain.md's open-drain tables, from a run of scripts/open_drain.sh.

  open_drain_table.py rate OUT        outflow against rho0 V b, breakthrough, the pressure at the drain
  open_drain_table.py critical OUT..  the level at the wall when the gas reaches the bare drain, fitted over the runs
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


def critical(*outs):
    # The flow the drain carried over the 0.1 s before the breakthrough [m^2/s] (the quasi-steady
    # critical height's q), then a least-squares line through log h_c against log q over the runs:
    # the 2D line sink gives h_c = 1.5 (q^2 / (pi^2 g))^(1/3) = 0.70 (q^2 / g)^(1/3).
    points = []
    for out in outs:
        s = json.load(open(out + "/summary.json"))
        v = s["validation"]
        t_b = v.get("breakthrough_time")
        if t_b is None:
            print(f"{out}: no breakthrough by t = {s['sim_time']:.2f} s")
            continue
        level = next(r["level_at_wall"] for r in rows(out + "/probes.csv") if abs(r["t"] - t_b) < 1e-9)
        volume = {round(r["t"], 9): r["fluid_volume"] for r in rows(out + "/diagnostics.csv")}
        q = (volume[round(t_b - 0.1, 9)] - volume[round(t_b, 9)]) / 0.1
        scale = (q * q / G) ** (1 / 3)
        points.append((q, level))
        print(f"{out}: outflow {v['outflow_rate']:.2f} kg/s/m ({v['outflow_rate_over_expected']:.3f} of rho0 V b), starved "
              f"{'at %.2f s' % v['starved_at'] if 'starved_at' in v else 'no'}; breakthrough {t_b:.3f} s at a level of "
              f"{level * 100:.2f} cm at the wall; q then {q:.5f} m^2/s, (q^2/g)^(1/3) = {scale * 100:.2f} cm, "
              f"h_c / (q^2/g)^(1/3) = {level / scale:.3f}; wall {s['wall_seconds']:.0f} s")
    if len(points) >= 2:
        x = [math.log(q) for q, _ in points]
        y = [math.log(h) for _, h in points]
        mx, my = sum(x) / len(x), sum(y) / len(y)
        slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)
        constant = math.exp(my - slope * mx) / G ** (-slope / 2)  # h_c = constant q^slope g^(-slope/2)
        print(f"fit over {len(points)} runs: h_c ~ q^{slope:.3f} (the line sink: 2/3), h_c = {constant:.3g} q^{slope:.2f} g^{-slope / 2:.2f}; "
              f"mean h_c / (q^2/g)^(1/3) = {sum(h / (q * q / G) ** (1 / 3) for q, h in points) / len(points):.3f} (the line sink: 0.70)")


def torricelli(out):
    diagnostics = rows(out + "/diagnostics.csv")
    # The mean level from the fluid's mass over W (the dip over the drain is local; with the zone
    # below the floor, the jet falling to it is counted too, a few per cent of the water, nearly
    # constant). Torricelli's law for a slot of width b in a tank of width W:
    # dh/dt = -C b sqrt(2 g h) / W, so sqrt(h) falls linearly, d sqrt(h)/dt = -C b sqrt(2 g) / (2 W).
    # C from a least-squares line through sqrt(h) over 0.1 - 1.2 s (after the start-up, before the
    # level is a few spacings), and over each 0.2 s.
    def fitted(t0, t1):
        pts = [(r["t"], math.sqrt(r["mass"] / (RHO0 * W))) for r in diagnostics if t0 - 1e-9 <= r["t"] <= t1 + 1e-9]
        mt = sum(t for t, _ in pts) / len(pts)
        ms = sum(s for _, s in pts) / len(pts)
        slope = sum((t - mt) * (s - ms) for t, s in pts) / sum((t - mt) ** 2 for t, _ in pts)
        return -slope * 2 * W / (HOLE * math.sqrt(2 * G))
    level = {round(r["t"], 9): r["mass"] / (RHO0 * W) for r in diagnostics}
    print(f"{out}: C = {fitted(0.1, 1.2):.3f} over 0.1 - 1.2 s (the 2D slot's pi / (pi + 2) = 0.611); over each 0.2 s "
          "(mean level at its start): "
          + ", ".join(f"{t:.1f} - {t + 0.2:.1f} s ({level[round(t, 9)] * 100:.1f} cm) {fitted(t, t + 0.2):.3f}"
                      for t in (0.1, 0.3, 0.5, 0.7, 0.9, 1.1) if round(t + 0.2, 9) in level))


{"rate": rate, "critical": critical, "torricelli": torricelli}[sys.argv[1]](*(a.rstrip("/") for a in sys.argv[2:]))
