#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and run the main job on its built-in defaults.
# Until the `run` campaign exists the main job certifies the bundled example: a mesh of an
# exactly cocircular lattice (a Delaunay triangulation that is not unique), checked against its
# input with exact arithmetic.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CIRCUMSPECT_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
"$build/cli/circumspect" check "$root/examples/data/lattice.node" "$root/examples/data/lattice-mesh"
