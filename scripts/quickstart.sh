#!/usr/bin/env bash
# Installs what is missing, builds, runs the built-in dam break (3200 fluid particles, 1 s of
# flow) and plots it against Martin & Moyce (1952). Output in out/dam_break/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target sph
build/apps/sph/sph run dam_break --out out/dam_break "$@"
scripts/plot_dam_break.sh out/dam_break
echo "Look at: out/dam_break/pictures.png, front.png, height.png; open out/dam_break/particles.pvd in ParaView."
