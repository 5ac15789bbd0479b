#pragma once
// Exact floating-point expansion arithmetic (Priest; Shewchuk, "Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", 1997), written afresh for this library.
//
// An expansion is an array e[0..n) of doubles whose exact sum is the value represented, ordered by
// increasing magnitude (zeros may appear anywhere unless a function says it eliminates them) and
// nonoverlapping. Every function here is exact ONLY under the model of Shewchuk's proofs:
// IEEE binary64, round-to-nearest-even, no overflow and no underflow (no result, rounded or
// exact, ever subnormal). The caller (adaptive.cpp) guarantees that model by an exponent window
// on the input coordinates; see there. TwoProduct uses std::fma, which is exact whenever the
// error term is representable, which the same window guarantees.
//
// Lengths are always >= 1: the value zero is the one-component expansion {0}.

#include <cmath>

namespace circumspect::predicates::detail {

// x + y == a + b exactly, x = fl(a + b). Knuth's branch-free TwoSum.
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

// x + y == a + b exactly; requires |a| >= |b| (or a == 0). Dekker's FastTwoSum.
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}

// The roundoff of x = fl(a - b): a - b == x + y exactly.
inline double two_diff_tail(double a, double b, double x) {
  const double bv = a - x;
  const double av = x + bv;
  return (a - av) + (bv - b);
}

// x + y == a · b exactly, x = fl(a · b).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

// (a1 + a0) - (b1 + b0) as a four-component expansion x[0..3] (zeros possible). Inputs are
// two-component expansions with a1, b1 the larger parts (Shewchuk's Two_Two_Diff).
inline void two_two_diff(double a1, double a0, double b1, double b0, double x[4]) {
  double j, k0;
  // (a1 + a0) - b0 == j + k0 + x0
  double d = a0 - b0;
  x[0] = two_diff_tail(a0, b0, d);
  two_sum(a1, d, j, k0);
  // (j + k0) - b1 == x3 + x2 + x1
  d = k0 - b1;
  x[1] = two_diff_tail(k0, b1, d);
  two_sum(j, d, x[3], x[2]);
}

// The sign of an expansion: that of its largest nonzero component.
inline int expansion_sign(int n, const double* e) {
  for (int i = n - 1; i >= 0; --i) {
    if (e[i] > 0) return 1;
    if (e[i] < 0) return -1;
  }
  return 0;
}

// An approximation of the value (the components summed smallest first).
inline double expansion_estimate(int n, const double* e) {
  double s = e[0];
  for (int i = 1; i < n; ++i) s += e[i];
  return s;
}

inline void expansion_negate(int n, double* e) {
  for (int i = 0; i < n; ++i) e[i] = -e[i];
}

// h = e + f, zeros eliminated; h has at most elen + flen components and must not alias e or f.
// Requires e, f strongly nonoverlapping; h is then strongly nonoverlapping (Shewchuk, Thm. 13,
// round-to-even). Shewchuk's fast_expansion_sum_zeroelim, without its read past the arrays' ends.
int expansion_sum(int elen, const double* e, int flen, const double* f, double* h);

// h = b · e, zeros eliminated; h has at most 2·elen components and must not alias e.
// Requires e nonoverlapping; if e is nonadjacent so is h (Shewchuk, Thm. 19).
int scale_expansion(int elen, const double* e, double b, double* h);

// An equal expansion with as few components as one renormalisation gives; the result is
// nonadjacent (Shewchuk, Thm. 23). h may alias e. Returns the new length.
int compress(int elen, const double* e, double* h);

// h = e · f for nonadjacent e and f; at most 2·elen·flen components (h must hold that many, and
// scratch at least as many more plus 2·elen). h is strongly nonoverlapping.
int multiply_expansions(int elen, const double* e, int flen, const double* f, double* h,
                        double* scratch);

}  // namespace circumspect::predicates::detail
