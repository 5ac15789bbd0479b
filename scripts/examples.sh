#!/usr/bin/env bash
# Builds and runs examples/ against the installed package, as a user would:
#   1. cmake --install BUILD into a temporary prefix,
#   2. configure examples/ with only that prefix on CMAKE_PREFIX_PATH (and the same compiler:
#      the libraries are static C++), build it, run its tests. The examples compile as Debug
#      (-O0: under half the time of -O2 for the Catch2 main, which is most of this script's time)
#      against the installed configuration (CMake takes an imported target's only configuration
#      when none matches, as for Debian's Qhull).
# Usage: scripts/examples.sh [BUILD]   (default build/ or $CIRCUMSPECT_BUILD_DIR; it must be
# built). CTest runs it as examples.installed_package. The prefix is removed afterwards unless
# CIRCUMSPECT_KEEP_EXAMPLES=1.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-${CIRCUMSPECT_BUILD_DIR:-$root/build}}" && pwd)
jobs=${CIRCUMSPECT_JOBS:-2}

work=$(mktemp -d "$build/examples.XXXXXX")
if [ "${CIRCUMSPECT_KEEP_EXAMPLES:-0}" != 1 ]; then trap 'rm -rf "$work"' EXIT; fi
prefix=$work/prefix

echo "== install $build into $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"

cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
config=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")
echo "== configure examples/ ($cxx, Debug against the installed ${config:-no build type})"
# No package registry: the package must come from the prefix, never from the build tree.
cmake -S "$root/examples" -B "$work/build" -G Ninja \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
found=$(sed -n 's/^circumspect_DIR:[A-Z]*=//p' "$work/build/CMakeCache.txt")
case "$found" in
  "$prefix"/*) echo "   circumspect found in $found" ;;
  *) echo "examples: circumspect was found in '$found', not in $prefix" >&2; exit 1 ;;
esac

echo "== build examples/"
cmake --build "$work/build" -j "$jobs"
echo "== run the examples' tests"
ctest --test-dir "$work/build" --output-on-failure
