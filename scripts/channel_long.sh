#!/usr/bin/env bash
# The built-in channel for 20 flow-through times (length / U = 5 s each: 100 s), into
# out/channel_long (or OUT): the fluid particle count, the flow, the centre-line velocity against
# Poiseuille's 1.5 U and the mass balance, from the second flow-through on, printed and as the
# table of docs/reports/validation.md#a-channel-with-an-inlet-and-an-outlet (OUT/table.md, which
# the validation suite reads). About 11 minutes on one core.
#   [BUILD=build] [OUT=out/channel_long] scripts/channel_long.sh [--set KEY=VALUE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
sph="${BUILD:-build}/apps/sph/sph"
out=${OUT:-out/channel_long}
"$sph" run channel --quiet --overwrite --out "$out" --set end_time=100 --set output_interval=0.5 --set vtk=off \
  --set 'pictures=[]' "$@" || true
python3 - "$out" <<'PY'
import csv, json, statistics, sys
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
d = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(out + "/diagnostics.csv"))]
p = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(out + "/probes.csv"))]
U, flow_through = 0.01, 5.0
developed = [r for r in d if r["t"] >= flow_through]
count = [r["fluid_particles"] for r in developed]
mean = statistics.mean(count)
print(f"{out}: {s['status']} at t = {s['sim_time']:.1f} s ({s['sim_time'] / flow_through:.1f} flow-through times); "
      f"{s.get('diagnosis') or 'no diagnosis'}")
print(f"fluid particles: {d[0]['fluid_particles']:.0f} at t = 0; from t = {flow_through:g} s: mean {mean:.1f}, "
      f"{min(count):.0f} - {max(count):.0f} ({(min(count) - mean) / mean * 100:+.2f} % / {(max(count) - mean) / mean * 100:+.2f} %), "
      f"drift over the run {(statistics.mean(count[-20:]) - statistics.mean(count[:20])) / mean * 100:+.2f} %")
print(f"largest |mass balance error| {max(abs(r['mass_balance_error']) for r in d):.3g} kg/m; in {d[-1]['inflow_mass']:.4f}, "
      f"out {d[-1]['drained_mass']:.4f} kg/m")
# Poiseuille's pressure falls by 12 mu U / H^2 per metre to zero at the outlet's face (x = 0.05 m).
gradient = 12 * 0.01 * U / 0.01 ** 2
medians = {}
for name, ref in (("flow_in", 1000 * U * 0.01), ("flow_middle", 1000 * U * 0.01), ("flow_out", 1000 * U * 0.01), ("u_centre", 1.5 * U),
                  ("p_middle", gradient * 0.025), ("p_downstream", gradient * 0.01)):
    v = [r[name] for r in p if r["t"] >= flow_through]
    medians[name] = statistics.median(v)
    print(f"{name}: median {medians[name]:.5g} ({(medians[name] / ref - 1) * 100:+.2f} % of {ref:g}), "
          f"{min(v):.5g} - {max(v):.5g}")
drop = medians["p_middle"] - medians["p_downstream"]
print(f"pressure drop from 0.5 to 0.8 length: {drop:.4f} Pa ({(drop / (gradient * 0.015) - 1) * 100:+.1f} % of {gradient * 0.015:.3f})")

def spread(name, ref, digits):
    v = [r[name] for r in p if r["t"] >= flow_through]
    return (f"median {medians[name]:.{digits}f} ({(medians[name] / ref - 1) * 100:+.1f} %), "
            f"{min(v):.{digits}f} - {max(v):.{digits}f}")
early, late = statistics.mean(count[:20]), statistics.mean(count[-20:])
with open(out + "/table.md", "w") as t:
    t.write(f"| from t = {flow_through:g} s (the first flow-through) to {s['sim_time']:g} s | measured | reference |\n|---|---|---|\n")
    t.write(f"| fluid particles | mean {mean:.1f}, {min(count):.0f} - {max(count):.0f} ({(min(count) - mean) / mean * 100:+.2f} % / "
            f"{(max(count) - mean) / mean * 100:+.2f} %); the first ten against the last ten seconds' mean: "
            f"{(late - early) / mean * 100:+.2f} % | constant within 1 % |\n")
    t.write(f"| mass balance (in - out - change inside) | at most {max(abs(r['mass_balance_error']) for r in d):.2g} kg/m in any row; "
            f"{d[-1]['inflow_mass']:.3f} kg/m in, {d[-1]['drained_mass']:.3f} out | round-off |\n")
    t.write(f"| flow through the middle | {spread('flow_middle', 1000 * U * 0.01, 5)} kg/s/m | rho0 U H = 0.1 |\n")
    t.write(f"| centre-line velocity at 0.8 length | {spread('u_centre', 1.5 * U, 6)} m/s | Poiseuille's 1.5 U = 0.015 |\n")
    t.write(f"| pressure drop from 0.5 to 0.8 length | {medians['p_middle']:.4f} - {medians['p_downstream']:.4f} = {drop:.4f} Pa "
            f"(medians, {(drop / (gradient * 0.015) - 1) * 100:+.1f} %) | 12 mu U / H^2 x 0.3 length = {gradient * 0.015:.3f} Pa |\n")
print(open(out + "/table.md").read(), end="")
PY
