#pragma once
// What every fuzz target needs beside its own check: the implementation it names (a missing one
// is a build misconfiguration, reported before any input runs) and a one-line account of the
// violations a finding reports.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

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

}  // namespace circumspect::fuzz
