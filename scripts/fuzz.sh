#!/usr/bin/env bash
# Fuzzes every libFuzzer target for SECONDS each (default 20), starting from corpus/<target>/.
#   scripts/fuzz.sh [SECONDS] [TARGET...]
# New coverage goes to a scratch corpus, not into corpus/: a finding is shrunk, understood and
# committed by hand, with a test (DEVELOPERS.md habits). A finding leaves its crash file in
# $CIRCUMSPECT_FUZZ_BUILD_DIR/findings/ and makes this script exit 1.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
fuzz_build=${CIRCUMSPECT_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-20}
shift || true
targets=("$@")
# Targets with open findings (docs/open-findings/): a short run would stop on a known finding at
# random, so the default run leaves them out and says so; ctest still replays their corpus, and
# naming one on the command line runs it. None is open now (fuzz_refine's last one was fixed in
# issue 8; docs/open-findings/refine/README.md).
open_findings=()
if [ ${#targets[@]} -eq 0 ]; then
  targets=()
  for dir in "$root"/corpus/fuzz_*/; do
    name=$(basename "$dir")
    if [[ " ${open_findings[*]} " == *" $name "* ]]; then
      echo "-- $name: not run (open findings in docs/open-findings/; run it by name)"
      continue
    fi
    targets+=("$name")
  done
fi
findings="$fuzz_build/findings"
mkdir -p "$findings"
status=0
for target in "${targets[@]}"; do
  binary="$fuzz_build/fuzz/$target"
  if [ ! -x "$binary" ]; then
    echo "fuzz.sh: $binary is not built" >&2
    exit 2
  fi
  # libFuzzer's -timeout is for hangs. fuzz_refine refines up to 2·10^4 Steiner points and
  # certifies the mesh exactly, which under ASan takes up to about 9 s on a quiet machine (0.6 s
  # optimised, no sanitizer); 10 s stopped a run on such a unit while builds ran beside it. A
  # few units took far longer in the check, where properties' MeshGrid registered each triangle
  # in every cell of its bounding box (a unit of 2026-12-21: 45 s under ASan beside a CI run);
  # its levels (2026-12-23) took one such unit from 13 s to 4 s under ASan. Units with
  # coordinates hundreds of orders of magnitude apart still spend 10 s or more in exact
  # arithmetic under ASan (0.7 s optimised): 60 s keeps such a unit from passing for a hang.
  timeout=10
  [ "$target" = fuzz_refine ] && timeout=60
  scratch=$(mktemp -d)
  echo "-- $target: ${seconds}s"
  if ! "$binary" -max_total_time="$seconds" -print_final_stats=1 -timeout="$timeout" -rss_limit_mb=4096 \
      -artifact_prefix="$findings/$target-" "$scratch" "$root/corpus/$target" \
      >"$fuzz_build/$target.log" 2>&1; then
    echo "FINDING in $target (log: $fuzz_build/$target.log):"
    grep -E "FINDING|ERROR|SUMMARY|Test unit written" "$fuzz_build/$target.log" | head -20
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$fuzz_build/$target.log" | tail -2
  fi
  rm -rf "$scratch"
done
exit $status
