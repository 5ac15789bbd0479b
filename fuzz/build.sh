#!/bin/bash -eu
# OSS-Fuzz / ClusterFuzzLite build script: builds every fuzz target of circumspect and installs
# it in $OUT with its seed corpus and options.
#
#   CXX, CXXFLAGS       compiler and flags (the sanitizer and -fsanitize=fuzzer-no-link come
#                       from here; the project's own CIRCUMSPECT_SANITIZE stays off)
#   LIB_FUZZING_ENGINE  how a target links its engine (libFuzzer: -fsanitize=fuzzer)
#   OUT                 where binaries, <target>_seed_corpus.zip and <target>.options go
#   WORK                scratch space for the CMake build (default: a temporary directory)
#   SRC                 unused: the sources are found from this script's own location
#   JOBS                parallel build jobs (default: every core)
#
# Locally, for example:
#   CXX=clang++ CXXFLAGS="-fsanitize=address -fsanitize=fuzzer-no-link" \
#   LIB_FUZZING_ENGINE=-fsanitize=fuzzer OUT=/tmp/oss-out fuzz/build.sh

: "${CXX:?CXX must name the compiler}"
: "${OUT:?OUT must name the output directory}"
CXXFLAGS="${CXXFLAGS:-}"
LIB_FUZZING_ENGINE="${LIB_FUZZING_ENGINE:--fsanitize=fuzzer}"
JOBS="${JOBS:-$(nproc)}"

source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Each target links its engine with CIRCUMSPECT_FUZZ_ENGINE (fuzz/CMakeLists.txt), so libFuzzer,
# AFL++'s driver or honggfuzz's work alike.
engine_args=(-DCIRCUMSPECT_FUZZ_ENGINE="$LIB_FUZZING_ENGINE")

if [[ -n "${WORK:-}" ]]; then
  build_dir="$WORK/circumspect-build"
else
  build_dir="$(mktemp -d)"
fi
mkdir -p "$OUT" "$build_dir"

generator=()
if command -v ninja > /dev/null; then generator=(-G Ninja); fi

# Build type "OSSFuzz" has no flags of its own, so $CXXFLAGS alone sets optimisation and debug
# information (as OSS-Fuzz expects); assertions stay on. The runner image has only the C and
# C++ runtimes, so the other shared libraries (GMP, Qhull ...) are shipped in $OUT/lib and
# found through the binaries' run path ($ORIGIN is for the loader, not the shell).
# shellcheck disable=SC2016
cmake -S "$source_dir" -B "$build_dir" ${generator[@]+"${generator[@]}"} \
  -DCMAKE_BUILD_TYPE=OSSFuzz \
  -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DCMAKE_BUILD_RPATH='$ORIGIN/lib' \
  -DCIRCUMSPECT_LIBFUZZER=ON \
  -DCIRCUMSPECT_SANITIZE=OFF \
  -DCIRCUMSPECT_TESTS=OFF \
  -DCIRCUMSPECT_BENCH=OFF \
  ${engine_args[@]+"${engine_args[@]}"}
cmake --build "$build_dir" --target fuzz_targets -j "$JOBS"

# Libraries the runner image is assumed to have; everything else a target needs is copied.
is_runtime_library() {
  case "$1" in
    linux-vdso.so.*|ld-linux*|libc.so.*|libm.so.*|libdl.so.*|librt.so.*|libpthread.so.*| \
    libstdc++.so.*|libgcc_s.so.*|libc++.so.*|libc++abi.so.*|libunwind.so.*) return 0 ;;
    *) return 1 ;;
  esac
}

# Maximum input sizes: the point targets decode at most 64 points (1028 bytes as raw bits; a
# readable .node seed of 64 points takes up to about 3 KB), fuzz_predicates 16.
max_len_of() {
  case "$1" in
    fuzz_predicates) echo 1024 ;;
    fuzz_io) echo "" ;;
    *) echo 4096 ;;
  esac
}

targets=()
for binary in "$build_dir"/fuzz/fuzz_*; do
  if [[ -f "$binary" && -x "$binary" ]]; then targets+=("$(basename "$binary")"); fi
done
if [[ ${#targets[@]} -eq 0 ]]; then
  echo "build.sh: no fuzz target was built in $build_dir/fuzz" >&2
  exit 1
fi

mkdir -p "$OUT/lib"
for target in "${targets[@]}"; do
  cp "$build_dir/fuzz/$target" "$OUT/$target"
  ldd "$build_dir/fuzz/$target" | while read -r name arrow path _; do
    [[ "$arrow" == "=>" && -f "$path" ]] || continue
    is_runtime_library "$name" || cp -L "$path" "$OUT/lib/$name"
  done

  corpus="$source_dir/corpus/$target"
  if [[ -d "$corpus" ]]; then
    rm -f "$OUT/${target}_seed_corpus.zip"
    (cd "$corpus" && zip -q -j "$OUT/${target}_seed_corpus.zip" ./*)
  fi

  max_len="$(max_len_of "$target")"
  if [[ -n "$max_len" ]]; then
    printf '[libfuzzer]\nmax_len = %s\n' "$max_len" > "$OUT/$target.options"
  fi
done
rmdir --ignore-fail-on-non-empty "$OUT/lib"

echo "build.sh: installed ${targets[*]} in $OUT"
