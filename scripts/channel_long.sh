#!/usr/bin/env bash
# The built-in channel for 20 flow-through times (length / U = 5 s each: 100 s), into
# out/channel_long: the fluid particle count, the flow, the centre-line velocity against
# Poiseuille's 1.5 U and the mass balance, from the second flow-through on
# (docs/reports/validation.md#a-channel-with-an-inlet-and-an-outlet). About 10 minutes on one core.
#   [BUILD=build] scripts/channel_long.sh [--set KEY=VALUE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
sph="${BUILD:-build}/apps/sph/sph"
out=out/channel_long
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
PY
