// fuzz_cdt: any bytes → a PSLG of at most 48 points and 32 segments (decode_pslg) → one
// constrained triangulator (the registry name CIRCUMSPECT_FUZZ_IMPL, fixed at build time: `cdt`
// once it is registered, its CGAL peer until then) with the Robust kernel → the exact `cdt`
// checkers. Robust is exact, so any violation and any exception is a bug in the triangulator or
// in a checker: a finding either way, printed as a .poly.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "fuzz/decode.h"
#include "properties/check.h"
#include "fuzz/targets/target_support.h"
#include "registry/registry.h"

#ifndef CIRCUMSPECT_FUZZ_IMPL
#error "CIRCUMSPECT_FUZZ_IMPL names the implementation under test (fuzz/CMakeLists.txt)"
#endif

namespace {

using namespace circumspect;

constexpr std::size_t kMaxPoints = fuzz::kCdtTargetMaxPoints;
constexpr std::size_t kMaxSegments = fuzz::kCdtTargetMaxSegments;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Implementation& impl =
      fuzz::registered_or_abort("fuzz_cdt", CIRCUMSPECT_FUZZ_IMPL);
  fuzz::certified_cdt(impl, fuzz::decode_pslg(data, size, kMaxPoints, kMaxSegments));
  return 0;
}
