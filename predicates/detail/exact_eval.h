#pragma once
// Stages 2 and 3: the exact evaluation behind Robust's filter, and all of Exact.
//
// Stage 2 (adaptive.cpp) is floating-point expansion arithmetic. It is exact only while no
// operation overflows or underflows, which holds when every nonzero coordinate v has its
// exponent e(v) = floor(log2 |v|) inside a window [lo, hi]:
//
//   Granularity. A double with e(v) >= lo is a multiple of g = 2^(lo - 52). Sums, differences,
//   products and their correctly rounded values preserve "multiple of 2^k" (for k >= -1074: a
//   rounded result is either exact or a multiple of its own ulp, which is then >= 2^k). So every
//   exact or rounded value of a polynomial of degree n in the coordinates is a multiple of g^n,
//   and if nonzero it is at least g^n. Stage 2 multiplies such values by error-bound constants
//   no smaller than 2^-103 (Shewchuk's ccwerrboundC = (9 + 64u)u^2 > 2^-103).
//   Magnitude. |v| < 2^(hi+1), so differences are below 2^(hi+2), and a degree-n value with
//   K terms is below K·2^(n(hi+2)).
//
//   orient2d (degree 2): window [-400, 500]. g^2 = 2^-904, times 2^-103 is 2^-1007 > 2^-1022:
//     nothing is ever subnormal. Values below 2·2^1004 = 2^1005 < 2^1024: nothing overflows.
//   incircle (degree 4): window [-170, 250]. g^4 = 2^-888, times 2^-103 is 2^-991: normal.
//     Values below 12·2^1008 < 2^1012 (each of the 12 monomials is below 2^(4·252)).
//   So all of Shewchuk's lemmas (proved for p-bit arithmetic without over- or underflow) apply,
//   TwoProduct's error term is representable (std::fma returns it exactly), and the error
//   bounds of the adaptive stages are sound.
//
// Coordinates outside the window but whose exponent spread (max e - min e over the nonzero ones)
// fits its width (900 for orient2d, 420 for incircle) are first multiplied by one power of two
// 2^k that brings them inside: exact (the results are normal doubles), and every sign is
// unchanged because the determinants are homogeneous. Anything wider goes to stage 3
// (bigint.cpp): GMP integers at a common binary exponent, exact for every finite double.
//
// Shewchuk's published predicates skip this check, and their expansions underflow for inputs
// below about 1e-80 (and overflow for incircle coordinates near 1e+76), returning wrong signs.

#include "core/types.h"
#include "predicates/kernel.h"

namespace circumspect::predicates::detail {

struct ExponentWindow {
  int lo, hi;  // allowed floor(log2 |v|) of every nonzero coordinate
};
inline constexpr ExponentWindow kOrient2dWindow{-400, 500};
inline constexpr ExponentWindow kIncircleWindow{-170, 250};

// Stage 2. Precondition: every nonzero coordinate inside the predicate's window.
int orient2d_expansion(const Point& a, const Point& b, const Point& c);
int incircle_expansion(const Point& a, const Point& b, const Point& c, const Point& d);

// Stage 3. Any finite coordinates.
int orient2d_bigint(const Point& a, const Point& b, const Point& c);
int incircle_bigint(const Point& a, const Point& b, const Point& c, const Point& d);
// The meeting point of lines ab and cd, each coordinate the exact rational rounded to the nearest
// double (ties to even); std::domain_error when the lines are parallel.
Point intersection_bigint(const Point& a, const Point& b, const Point& c, const Point& d);

// Stages 2-3 behind the window test and scaling; counts the deciding tier in tier_counters.
int exact_orient2d(const Point& a, const Point& b, const Point& c);
int exact_incircle(const Point& a, const Point& b, const Point& c, const Point& d);

// This thread's tier counters (kernel.cpp). constinit: no dynamic initialisation, so access
// from other translation units needs no TLS wrapper call.
extern constinit thread_local TierCounts tier_counters;

}  // namespace circumspect::predicates::detail
