#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, with AddressSanitizer and UBSan) and runs each on the
# committed corpus for SECONDS (default 30). New inputs go to a scratch copy, not the corpus; a
# crash leaves its input in build-fuzz/ and fails the script.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
scripts/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DSPH_BUILD_FUZZERS=ON \
  -DSPH_BUILD_TESTS=OFF -DSPH_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-fuzz -j "$(nproc)" --target scene_fuzzer expression_fuzzer
for target in scene expression; do
  scratch=build-fuzz/corpus_$target
  rm -rf "$scratch" && mkdir -p "$scratch" && cp fuzz/corpus/$target/* "$scratch"/
  (cd build-fuzz && ./fuzz/${target}_fuzzer -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
     -max_len=4096 -print_final_stats=1 "../$scratch" 2>&1 | grep -E "^(Done|stat::number_of_executed_units|INFO: seed corpus)|ERROR|SUMMARY" || true)
  # compgen, not ls: ls fails when any one pattern matches nothing, which hid a crash once.
  if compgen -G "build-fuzz/crash-*" > /dev/null || compgen -G "build-fuzz/timeout-*" > /dev/null ||
     compgen -G "build-fuzz/oom-*" > /dev/null; then
    ls build-fuzz/crash-* build-fuzz/timeout-* build-fuzz/oom-* 2>/dev/null || true
    echo "fuzz: $target found a failing input" >&2
    exit 1
  fi
done
echo "fuzz: no failure in ${seconds} s per target"
