#!/usr/bin/env bash
# Installs what is missing, builds and runs the built-in dam break (3200 fluid particles, 1 s of
# flow): labelled pictures, a movie, and plots against Martin & Moyce (1952) and of the stability
# measures. Output in out/dam_break/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSPH_MPI=ON
cmake --build build -j "$(nproc)" --target sph
build/apps/sph/sph run dam_break --out out/dam_break --overwrite --set movie=on "$@"
echo "Look at, in out/dam_break/: movie.gif, pictures.png, front.png and height.png (against the experiment),"
echo "diagnostics.png (conservation and stability); particles.pvd opens in ParaView."
