#!/usr/bin/env bash
# Configures and builds circumspect with GCC into build/ (or $CIRCUMSPECT_BUILD_DIR).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CIRCUMSPECT_BUILD_DIR:-$root/build}
jobs=${CIRCUMSPECT_JOBS:-$(nproc)}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=g++ "$@" >/dev/null
cmake --build "$build" -j "$jobs"
