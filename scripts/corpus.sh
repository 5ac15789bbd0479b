#!/usr/bin/env bash
# Corpus upkeep for a point target (fuzz_dnc, fuzz_differential …): after a long fuzz run,
# minimise corpus/TARGET together with the new units and store the result readable again.
#   scripts/corpus.sh merge TARGET NEW_UNITS_DIR...
# 1. libFuzzer's -merge=1 adds to the corpus the smallest set of new units that covers what the
#    corpus does not (the binary comes from $CIRCUMSPECT_FUZZ_BUILD_DIR); the corpus's own files,
#    the named and documented seeds, all stay;
# 2. `circumspect corpus readable` turns every kept binary unit into a .node file with the same
#    points (exact doubles, '#' header), which the targets decode to the same points;
# 3. a kept unit identical to a file already in corpus/TARGET stays that file.
# The readable files are the libFuzzer seed corpus as they are (a '#' buffer decodes as .node),
# so the other direction needs no conversion: pass corpus/TARGET to the fuzzer.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
fuzz_build=${CIRCUMSPECT_FUZZ_BUILD_DIR:-$root/build-fuzz}
build=${CIRCUMSPECT_BUILD_DIR:-$root/build}
[ "${1:-}" = merge ] && [ $# -ge 3 ] || { echo "usage: $0 merge TARGET NEW_UNITS_DIR..." >&2; exit 2; }
target=$2
shift 2
binary="$fuzz_build/fuzz/$target"
corpus="$root/corpus/$target"
[ -x "$binary" ] || { echo "corpus.sh: $binary is not built" >&2; exit 2; }
[ -x "$build/cli/circumspect" ] || { echo "corpus.sh: $build/cli/circumspect is not built" >&2; exit 2; }
max_points=64
[ "$target" = fuzz_predicates ] && max_points=16
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/merged"
cp "$corpus"/* "$work/merged/"
"$binary" -merge=1 -timeout=10 -rss_limit_mb=4096 "$work/merged" "$corpus" "$@" >"$work/merge.log" 2>&1 \
  || { tail -20 "$work/merge.log" >&2; exit 1; }
grep -E "MERGE-OUTER: [0-9]+ new files" "$work/merge.log" || true
# A kept unit identical to a corpus file stays that file (name and content, binary seeds
# included); new units become readable .node files (.poly for the constrained targets). fuzz_io's units are reader inputs, not point
# sets: they are kept as libFuzzer wrote them.
declare -A old
for f in "$corpus"/*; do [ -f "$f" ] && old[$(sha1sum <"$f" | cut -c1-40)]=$f; done
mkdir -p "$work/final" "$work/new"
for f in "$work/merged"/*; do
  [ -f "$f" ] || continue
  h=$(sha1sum <"$f" | cut -c1-40)
  if [ -n "${old[$h]:-}" ]; then cp "${old[$h]}" "$work/final/"; else cp "$f" "$work/new/"; fi
done
if [ -n "$(ls "$work/new")" ]; then
  if [ "$target" = fuzz_io ]; then
    for f in "$work/new"/*; do cp "$f" "$work/final/fuzz-$(sha1sum <"$f" | cut -c1-16)"; done
  else
    case "$target" in
      fuzz_cdt*) "$build/cli/circumspect" corpus readable --pslg "$work/new" -o "$work/final" ;;
      *) "$build/cli/circumspect" corpus readable "$work/new" -o "$work/final" --max-points "$max_points" ;;
    esac
  fi
fi
echo "corpus/$target: $(ls "$corpus" | wc -l) files before, $(ls "$work/final" | wc -l) after"
rm -rf "$corpus"
cp -r "$work/final" "$corpus"
