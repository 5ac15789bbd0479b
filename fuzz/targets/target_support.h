#pragma once
// What every fuzz target needs beside its own check: the implementation it names (a missing one
// is a build misconfiguration, reported before any input runs) and a one-line account of the
// violations a finding reports.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "fuzz/decode.h"
#include "properties/check.h"
#include "registry/registry.h"

namespace circumspect::fuzz {

inline const Implementation& registered_or_abort(const char* target, const char* name) {
  const Implementation* found = find_implementation(name);
  if (found == nullptr) {
    std::fprintf(stderr, "%s: no implementation named %s\n", target, name);
    std::abort();
  }
  return *found;
}

// "N violation(s); PROPERTY: reason; …" for the first five.
inline std::string describe_violations(const std::vector<properties::Violation>& violations) {
  std::string out = std::to_string(violations.size()) + " violation(s)";
  for (std::size_t i = 0; i < violations.size() && i < 5; ++i)
    out += "; " + violations[i].property + ": " + violations[i].reason;
  return out;
}

// The constrained targets' common step: `impl` triangulates `input` with the Robust kernel and
// the exact `cdt` check certifies the mesh; an exception or a violation is a finding (aborts).
inline Mesh certified_cdt(const Implementation& impl, const Input& input) {
  Options options;
  options.kernel = Kernel::robust;
  Mesh mesh;
  try {
    mesh = impl.triangulate(input, options);
  } catch (const std::exception& e) {
    report_pslg_finding(impl.name + " (robust) threw: " + e.what(), input);
  }
  properties::Expect expect;
  expect.kind = properties::Expectation::cdt;
  properties::Report report;
  try {
    report = properties::check(input, mesh, expect);
  } catch (const std::exception& e) {
    report_pslg_finding("the cdt check of " + impl.name + "'s mesh threw: " + e.what(), input);
  }
  if (!report.ok())
    report_pslg_finding(impl.name + " (robust) fails the cdt check: " +
                            describe_violations(report.violations),
                        input);
  return mesh;
}

}  // namespace circumspect::fuzz
