#!/usr/bin/env bash
# Strong scaling of the dam break over processes (a build with -DSPH_MPI=ON): one process of 1 and
# of 2 threads (the serial run), two processes of 1 thread, two of 2 threads (4 threads on the 2
# cores: oversubscribed). Each configuration runs to two end times and the step's cost is the difference
# over the difference in steps, so that building the scene and the first evaluation are left out.
# Prints seconds a step, the speed-up over one process of one thread, and each process's exchange
# (the halo and the migration) and wait (for the slowest process) as shares of a step.
#   bench/mpi_scaling.sh [BUILD] [RESOLUTION] [SHORT_END] [LONG_END]
# (the defaults: build, 707 = 10^6 fluid particles, 3e-5 and 9e-5 s: about 19 and 57 steps)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build} resolution=${2:-707} short=${3:-3e-5} long=${4:-9e-5}
sph=$build/apps/sph/sph
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_WAIT_POLICY=PASSIVE
scene=(dam_break --set resolution="$resolution" --set vtk=off --set pictures=[] --set movie=off --set output_interval=1 --quiet --fixed-threads)
configurations=("1 1" "1 2" "2 1" "2 2")
for c in "${configurations[@]}"; do
  read -r np threads <<<"$c"
  for end in "$short" "$long"; do
    launch=("$sph"); [ "$np" -gt 1 ] && launch=(mpirun -np "$np" --oversubscribe --bind-to none "$sph")
    "${launch[@]}" run "${scene[@]}" --threads "$threads" --set end_time="$end" --out "$work/${np}x${threads}_$end" 2>/dev/null
  done
done
python3 - "$work" "$short" "$long" "${configurations[@]}" <<'PY'
import json, sys
work, short, long, configs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def summary(np, threads, end):
    return json.load(open(f"{work}/{np}x{threads}_{end}/summary.json"))
rows, serial = [], None
for c in configs:
    np, threads = c.split()
    a, b = summary(np, threads, short), summary(np, threads, long)
    steps = b["steps"] - a["steps"]
    per_step = (b["wall_seconds"] - a["wall_seconds"]) / steps
    serial = serial or per_step
    shares = ""
    if "processes" in b:
        p, q = b["processes"], a["processes"]
        exch = [(x - y) / steps / per_step for x, y in zip(p["exchange_seconds"], q["exchange_seconds"])]
        wait = [(x - y) / steps / per_step for x, y in zip(p["wait_seconds"], q["wait_seconds"])]
        halo = [h / o for h, o in zip(p["halo_copies"], p["own_particles"])]
        shares = ("exchange " + " / ".join(f"{100 * e:.1f} %" for e in exch) + ", wait " + " / ".join(f"{100 * w:.1f} %" for w in wait)
                  + ", halo copies a particle " + " / ".join(f"{h:.3f}" for h in halo) + f", imbalance {p['last_imbalance']:.3f}")
    print(f"| {np} x {threads} | {b['fluid_particles'] + b['wall_particles']} | {steps} | {per_step:.3f} s | {serial / per_step:.2f} | {shares} |")
PY
