#pragma once
// The truth that checkers trust: exact predicates on the exact values of the input doubles.
//
// orient2d and incircle first try a floating-point filter with a running error bound (declining
// whenever it cannot certify the sign, overflow and underflow included), then decide exactly.
// The exact path is short and obviously correct by construction (each determinant is written
// once, as a template evaluated in __int128 when a bit budget proves it cannot overflow and in
// cpp_int otherwise): every double is an integer times a power of two,
// so each is converted to a Boost.Multiprecision integer at the smallest exponent among the
// arguments, and the determinant is evaluated in integer arithmetic, which has no rounding.
// Nothing here shares code with predicates/ (that independence is the point: a bug in the fast
// kernels must be caught by code that has none of it).
//
// Sign conventions are those of predicates/kernel.h: orient2d > 0 counter-clockwise; incircle > 0
// when d is inside the circle of counter-clockwise a, b, c; orient3d_lifted is the sign of
// det [x y x²+y² 1] over the rows a, b, c, d (computed as the 4×4 determinant, not via incircle).

#include "core/types.h"

namespace circumspect::oracle {

int orient2d(const Point& a, const Point& b, const Point& c);
int incircle(const Point& a, const Point& b, const Point& c, const Point& d);
int orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d);

// The exact integer evaluations alone, without the floating-point filter that the functions
// above try first. Tests compare the two paths; nothing else needs these.
namespace detail {
int exact_orient2d(const Point& a, const Point& b, const Point& c);
int exact_incircle(const Point& a, const Point& b, const Point& c, const Point& d);
int exact_orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d);
// The same with cpp_int always, never the 128-bit shortcut the functions above take for small
// integers at the common exponent.
int exact_orient2d_bigint(const Point& a, const Point& b, const Point& c);
int exact_incircle_bigint(const Point& a, const Point& b, const Point& c, const Point& d);
}  // namespace detail

}  // namespace circumspect::oracle
