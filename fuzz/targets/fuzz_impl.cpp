// fuzz_<impl>: any bytes → at most 64 points → one reference triangulator (the registry name
// CIRCUMSPECT_FUZZ_IMPL, fixed at build time) with the Robust kernel → the exact `dt` checkers.
// The Robust kernel is exact for every pair of finite doubles, so any violation, and any
// exception (a step budget run out, a structure an exact kernel cannot produce), is a bug in the
// triangulator or in a checker: a finding either way.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "fuzz/decode.h"
#include "properties/check.h"
#include "fuzz/targets/target_support.h"
#include "registry/registry.h"

#ifndef CIRCUMSPECT_FUZZ_IMPL
#error "CIRCUMSPECT_FUZZ_IMPL names the implementation under test (fuzz/CMakeLists.txt)"
#endif

namespace {

using namespace circumspect;

constexpr std::size_t kMaxPoints = 64;  // small inputs keep executions fast and findings short

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Implementation& impl =
      fuzz::registered_or_abort("fuzz_impl", CIRCUMSPECT_FUZZ_IMPL);
  Input input;
  input.points = fuzz::decode_points(data, size, kMaxPoints);
  Options options;
  options.kernel = Kernel::robust;
  Mesh mesh;
  try {
    mesh = impl.triangulate(input, options);
  } catch (const std::exception& e) {
    fuzz::report_finding(impl.name + " (robust) threw: " + e.what(), input.points);
  }
  properties::Report report;
  try {
    report = properties::check(input, mesh, properties::Expect{});
  } catch (const std::exception& e) {
    fuzz::report_finding("the dt check of " + impl.name + "'s mesh threw: " + e.what(),
                         input.points);
  }
  if (!report.ok())
    fuzz::report_finding(impl.name + " (robust) fails the dt check: " + fuzz::describe_violations(report.violations),
                         input.points);
  return 0;
}
