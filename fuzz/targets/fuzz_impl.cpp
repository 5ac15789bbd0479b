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
#include "registry/registry.h"

#ifndef CIRCUMSPECT_FUZZ_IMPL
#error "CIRCUMSPECT_FUZZ_IMPL names the implementation under test (fuzz/CMakeLists.txt)"
#endif

namespace {

using namespace circumspect;

constexpr std::size_t kMaxPoints = 64;  // small inputs keep executions fast and findings short

const Implementation& implementation_under_test() {
  static const Implementation* impl = [] {
    const Implementation* found = find_implementation(CIRCUMSPECT_FUZZ_IMPL);
    if (found == nullptr) {
      // A build misconfiguration, not an input's fault: stop before any input runs.
      std::fprintf(stderr, "fuzz_impl: no implementation named %s\n", CIRCUMSPECT_FUZZ_IMPL);
      std::abort();
    }
    return found;
  }();
  return *impl;
}

// "PROPERTY: reason" for the first few violations, and how many there were.
std::string describe(const properties::Report& report) {
  std::string out = std::to_string(report.violations.size()) + " violation(s)";
  for (std::size_t i = 0; i < report.violations.size() && i < 5; ++i)
    out += "; " + report.violations[i].property + ": " + report.violations[i].reason;
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Implementation& impl = implementation_under_test();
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
    fuzz::report_finding(impl.name + " (robust) fails the dt check: " + describe(report),
                         input.points);
  return 0;
}
