#pragma once
// `lift` with its step budgets exposed, for the tests (impl/lift/tests) that provoke them.

#include <cstdint>

#include "core/options.h"
#include "core/types.h"

namespace circumspect::impl::lift_detail {

// The hull throws std::runtime_error, naming the loop and the insertion it reached, when it
// creates more than facets_per_point·m + extra facets or relocates conflict-list points more
// than relocations_per_point_log·m·⌈log2 m⌉ + extra times (m = number of input points).
// For a random insertion order the expected totals are at most a few facets per point and
// O(log m) relocations per point, far below the defaults.
struct Budgets {
  uint64_t facets_per_point = 64;
  uint64_t relocations_per_point_log = 64;
  uint64_t extra = 1024;
};

Mesh lift(const Input& input, const Options& options, const Budgets& budgets);

}  // namespace circumspect::impl::lift_detail
