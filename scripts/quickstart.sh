#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and run the main job: the campaign
# (`circumspect run` with no flags) — every one of our triangulators on the bundled corpus and
# on every input family at sizes 3 … 10^5, certified with exact arithmetic and cross-checked
# with CGAL. Exit status 0 means a clean matrix. Extra arguments go to `circumspect run`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CIRCUMSPECT_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
"$build/cli/circumspect" run "$@"
