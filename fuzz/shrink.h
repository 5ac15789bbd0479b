#pragma once
// Delta debugging for failing inputs: given an input and a predicate "this candidate still fails
// in the same way", find a small input for which the predicate still holds. The predicate decides
// what "the same way" means (the same property violated, the same crash signal, a time-out); the
// campaign runs each candidate in a child process, so a candidate that crashes cannot take the
// shrinker down.
//
// Order of work: remove chunks of points (halves, quarters, … in the style of ddmin), then single
// points, then segments and holes; then simplify coordinates where the failure allows: a whole-set
// translation or power-of-two scaling towards small integers, then per coordinate 0, a small
// integer, another point's coordinate, fewer mantissa bits. For failures that depend on the count
// or the order of the points rather than their geometry it also tries moving the last point into
// a removed one's place, dropping every duplicate at once, and simplifying coordinates in chunks
// (fuzz/shrink.cpp says more). Every accepted step keeps the predicate true, so the result fails
// as the original did. The first call checks that `failing` fails, whatever the budget, and
// `tests` counts it.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "core/options.h"
#include "core/types.h"

namespace circumspect::fuzz {

using StillFails = std::function<bool(const Input&)>;

struct ShrinkOptions {
  std::size_t max_tests = 20000;  // calls of still_fails, at most
  double max_seconds = 60;        // wall time, at most
  bool simplify_coordinates = true;
  // Called after every accepted step with the current input (progress on long runs); may be empty.
  std::function<void(const Input&, std::size_t tests)> progress;
};

struct ShrinkResult {
  Input input;              // still fails (still_fails(input) was true when last tested)
  std::size_t tests = 0;    // how many candidates were tried
  bool budget_out = false;  // stopped by max_tests or max_seconds, not at a fixed point
};

// `failing` must satisfy still_fails (std::invalid_argument otherwise: there is nothing to
// shrink). Segments that lose an endpoint are dropped with it; indices are renumbered.
ShrinkResult shrink(const Input& failing, const StillFails& still_fails,
                    const ShrinkOptions& options = {});

// A Catch2 test case that reproduces the failure, ready to paste into a test file: the input
// written with exact (shortest round-trip) doubles, the implementation run through the registry
// and the expectation checked, e.g.
//   TEST_CASE("dnc: delaunay: edge (1, 3) is not locally Delaunay", "[regression]") { … }
// `what` is the one-line reason, used in the test name (quotes and backslashes escaped). A kernel
// other than Robust is set in the test's Options, so that the test reproduces the run: a Naive
// finding's test fails, as it should.
std::string catch2_snippet(const Input& input, std::string_view impl, std::string_view expect,
                           std::string_view what, Kernel kernel = Kernel::robust);

}  // namespace circumspect::fuzz
