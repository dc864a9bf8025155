#!/usr/bin/env bash
# Installs what is missing, builds (Release, warnings on) and runs the default test suite, then
# fuzzes the scene reader for a minute and runs the library's unit tests under the sanitizers.
# The long validation runs are left out here; scripts/validate.sh runs them.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSPH_MPI=ON
cmake --build build -j "$(nproc)"
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE validation
# Hardening: the scene parser and the expression compiler fuzzed (libFuzzer, ASan, UBSan) for 30 s
# each, and the library's unit tests under ASan and UBSan.
scripts/fuzz.sh 30
scripts/sanitize.sh
