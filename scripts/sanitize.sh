#!/usr/bin/env bash
# The unit tests of the library's parts under AddressSanitizer and UndefinedBehaviorSanitizer
# (gcc, -DSPH_SANITIZE=ON, in build-asan/): scenes, I/O, particles, neighbours, geometry, kernels,
# physics, integrators, diagnostics, refinement. The solver, methods and runner suites are left
# out for CI's time (they run the same code paths for many steps; scripts/sanitize.sh --all adds
# them).
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(scene_test io_test particles_test neighbours_test geometry_test kernels_test diagnostics_test refinement_test
         time_test physics_test boundary_test)
[ "${1:-}" = "--all" ] && targets+=(solver_test methods_test runner_test)
scripts/install-deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPH_SANITIZE=ON -DSPH_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-asan -j "$(nproc)" --target "${targets[@]}"
# Only the built suites are registered; `cli` needs the app, which is not built here. The channel's
# 3 s run is left out for the same reason as the solver suites (the openings' coarse runs cover it).
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit -E '^(cli|OpenBoundaries.ChannelRunsOnWhatItsInletFeedsIt)$'
