#pragma once
// Exact helpers beyond the three determinants of exact.h, for the checkers in properties/.
// Same method as exact.h: the doubles' exact values as integers at a common binary exponent,
// evaluated in Boost.Multiprecision integers; no rounding anywhere.

#include "core/types.h"

namespace circumspect::oracle {

// sign((b - a) · (d - c)): the dot product of two difference vectors.
int dot_sign(const Point& a, const Point& b, const Point& c, const Point& d);

// sign(det(a, b, c) - 2·area), where det(a, b, c) = (b - a) × (c - a) is twice the signed area
// of the triangle. `area` must be finite and >= 0; 2·area is taken exactly (no overflow: the
// doubling happens in integers).
int compare_twice_area(const Point& a, const Point& b, const Point& c, double area);

// Whether the closed segments [p, q] and [r, s] share at least one point (exact; degenerate
// segments p == q are points).
bool segments_intersect(const Point& p, const Point& q, const Point& r, const Point& s);

}  // namespace circumspect::oracle
