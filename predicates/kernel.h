#pragma once
// The geometric kernels that implementations compute with (DESIGN.md, predicates/).
//
// A kernel is a type with static member functions; implementations are templates over it, so
// the same triangulator runs with Naive, Robust or Exact predicates:
//
//   orient2d(a, b, c)          > 0 when a, b, c turn counter-clockwise, < 0 clockwise, 0 collinear.
//   incircle(a, b, c, d)       > 0 when d lies inside the circle through a, b, c taken
//                              counter-clockwise (for clockwise a, b, c the sign flips), 0 when
//                              the four points are cocircular (or a, b, c collinear and d on the
//                              line).
//   orient3d_lifted(a,b,c,d)   sign of det [x y x²+y² 1] over the rows a, b, c, d: the 3D
//                              orientation of the points lifted to the paraboloid. It equals
//                              incircle(a, b, c, d) as a polynomial; the lift triangulator asks it.
//
// One construction, for the constrained triangulator's crossing segments (DESIGN.md: constructed
// points are the only inexact step):
//   intersection(a, b, c, d)   the point where the lines ab and cd meet. Robust and Exact round
//                              the exact point to the nearest double in each coordinate (ties to
//                              even), so it lies in the bounding box of both segments when they
//                              cross; Naive evaluates the textbook formula in doubles. The lines
//                              must not be parallel (orient2d(c,d,a) != orient2d(c,d,b) exactly);
//                              std::domain_error otherwise.
//
// Results are -1, 0, +1. Laws every kernel but Naive obeys exactly (tested in tests/):
//   orient2d(a,b,c) = orient2d(b,c,a) = -orient2d(b,a,c)
//   incircle(a,b,c,d) = -incircle(b,a,c,d) = incircle(b,c,a,d) = -incircle(a,b,d,c)
//   translation by an exact vector and scaling by 2^k leave every sign unchanged.
//
// Naive    plain double evaluation; wrong near degeneracy (that is what it is for).
// Robust   a certified floating-point filter, then an exact evaluation when the filter cannot
//          certify the sign. Exact for every finite double input, including values whose
//          products would overflow, underflow or be subnormal.
// Exact    the exact evaluation alone, with no filter.
//
// Inputs must be finite; a NaN or infinite coordinate is a precondition violation (the readers
// in core/ reject such input before it gets here).

#include <cstdint>
#include <string_view>

#include "core/options.h"
#include "core/types.h"

namespace circumspect::predicates {

struct Naive {
  static constexpr std::string_view name = "naive";
  static int orient2d(const Point& a, const Point& b, const Point& c);
  static int incircle(const Point& a, const Point& b, const Point& c, const Point& d);
  static int orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d);
  static Point intersection(const Point& a, const Point& b, const Point& c, const Point& d);
};

struct Robust {
  static constexpr std::string_view name = "robust";
  static int orient2d(const Point& a, const Point& b, const Point& c);
  static int incircle(const Point& a, const Point& b, const Point& c, const Point& d);
  static int orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d);
  static Point intersection(const Point& a, const Point& b, const Point& c, const Point& d);
};

struct Exact {
  static constexpr std::string_view name = "exact";
  static int orient2d(const Point& a, const Point& b, const Point& c);
  static int incircle(const Point& a, const Point& b, const Point& c, const Point& d);
  static int orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d);
  static Point intersection(const Point& a, const Point& b, const Point& c, const Point& d);
};

// Naive's answers with a certificate: `certified` is true when the double evaluation's sign is
// provably the exact sign (the same error bound Robust's filter uses).
struct Certified {
  int sign;
  bool certified;
};
Certified naive_orient2d_certified(const Point& a, const Point& b, const Point& c);
Certified naive_incircle_certified(const Point& a, const Point& b, const Point& c, const Point& d);

// Which tier decided, counted per thread (STYLE.md 3: count how often each tier fires).
struct TierCounts {
  uint64_t filter = 0;     // certified by the floating-point filter
  uint64_t expansion = 0;  // decided by exact floating-point expansions
  uint64_t bigint = 0;     // decided by arbitrary-precision integers (exponent range too wide)
};
TierCounts& tier_counts();  // this thread's counters; reset by assigning TierCounts{}

// The runtime choice is core's Kernel (core/options.h), so Options reaches a template directly.
using KernelId = Kernel;
// "naive" | "robust" | "exact"; throws std::invalid_argument naming the valid choices otherwise.
KernelId parse_kernel(std::string_view name);
std::string_view kernel_name(KernelId id);

// Calls f(Naive{}), f(Robust{}) or f(Exact{}): how a runtime choice reaches a template.
template <class F>
decltype(auto) with_kernel(KernelId id, F&& f) {
  switch (id) {
    case KernelId::naive: return f(Naive{});
    case KernelId::exact: return f(Exact{});
    case KernelId::robust: break;
  }
  return f(Robust{});
}

}  // namespace circumspect::predicates
