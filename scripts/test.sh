#!/usr/bin/env bash
# Quick start 2: install what is missing, build, and run the whole test suite:
#   1. the GCC build and every CTest test (Catch2 unit tests, corpus replays),
#   2. the clang build of the libFuzzer targets with ASan + UBSan, each fuzzed briefly from its
#      corpus (a smoke run: CIRCUMSPECT_FUZZ_SECONDS each, default 20).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CIRCUMSPECT_BUILD_DIR:-$root/build}
fuzz_build=${CIRCUMSPECT_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${CIRCUMSPECT_FUZZ_SECONDS:-20}
jobs=$(nproc)

bash "$root/scripts/install-deps.sh"

echo "== GCC build and test suite"
bash "$root/scripts/build.sh"
ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 600

echo "== clang libFuzzer build (ASan + UBSan) and a ${seconds}s smoke run per target"
cmake -S "$root" -B "$fuzz_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCIRCUMSPECT_LIBFUZZER=ON -DCIRCUMSPECT_SANITIZE=ON \
  -DCIRCUMSPECT_TESTS=OFF -DCIRCUMSPECT_BENCH=OFF >/dev/null
cmake --build "$fuzz_build" -j "$jobs" --target fuzz_targets
bash "$root/scripts/fuzz.sh" "$seconds"
