#!/usr/bin/env bash
# Executions per second of every fuzz target on inputs of at most 64 points, with the target's
# full exact checking, one core: each replay binary (a GCC Release build: RelWithDebInfo and
# sanitizers would measure something else) runs its own inputs over and over for SECONDS.
#   bench/fuzz_exec_rate.sh [BUILD_DIR] [SECONDS]
# The inputs: every family of `circumspect gen --list` at 8, 16, 32 and 64 points, 3 seeds each,
# as readable .node files (decoding the text is part of each execution, as for corpus units).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-rel}
seconds=${2:-5}
cli="$build/cli/circumspect"
[ -x "$cli" ] || { echo "fuzz_exec_rate.sh: $cli is not built" >&2; exit 2; }
inputs=$(mktemp -d)
trap 'rm -rf "$inputs"' EXIT
for family in $("$cli" gen --list | cut -f1); do
  for n in 8 16 32 64; do
    for seed in 1 2 3; do "$cli" gen "$family" --n $n --seed $seed -o "$inputs/$family-$n-$seed.node"; done
  done
done
echo "$(ls "$inputs" | wc -l) inputs of 8-64 points; ${seconds} s per target, one core"
printf '%-22s %12s\n' target "exec/s"
for replay in "$build"/fuzz/replay_fuzz_*; do
  target=$(basename "$replay"); target=${target#replay_}
  [ "$target" = fuzz_io ] && continue  # reads files, not point sets: its inputs are its corpus
  rate=$("$replay" --for "$seconds" "$inputs" | sed -E 's/.*: ([0-9]+)\/s/\1/')
  printf '%-22s %12s\n' "$target" "$rate"
done
rate=$("$build/fuzz/replay_fuzz_io" --for "$seconds" "$root/corpus/fuzz_io" | sed -E 's/.*: ([0-9]+)\/s/\1/')
printf '%-22s %12s   (its own corpus)\n' fuzz_io "$rate"
