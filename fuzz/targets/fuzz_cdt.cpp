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
  Input input = fuzz::decode_pslg(data, size, kMaxPoints, kMaxSegments);
  Options options;
  options.kernel = Kernel::robust;
  Mesh mesh;
  try {
    mesh = impl.triangulate(input, options);
  } catch (const std::exception& e) {
    fuzz::report_pslg_finding(impl.name + " (robust) threw: " + e.what(), input);
  }
  properties::Expect expect;
  expect.kind = properties::Expectation::cdt;
  properties::Report report;
  try {
    report = properties::check(input, mesh, expect);
  } catch (const std::exception& e) {
    fuzz::report_pslg_finding("the cdt check of " + impl.name + "'s mesh threw: " + e.what(), input);
  }
  if (!report.ok())
    fuzz::report_pslg_finding(impl.name + " (robust) fails the cdt check: " + fuzz::describe_violations(report.violations), input);
  return 0;
}
