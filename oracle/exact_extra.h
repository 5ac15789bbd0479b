#pragma once
// Exact helpers beyond the three determinants of exact.h, for the checkers in properties/.
// Same method as exact.h: the doubles' exact values as integers at a common binary exponent,
// evaluated in Boost.Multiprecision integers; no rounding anywhere.

#include <string_view>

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

// sign(|p - a|² - |p - b|²): -1 when p is strictly nearer a than b (exact).
int compare_distances(const Point& p, const Point& a, const Point& b);

// sign(|p - a| - 2·|q - a|), decided as the sign of |p - a|² - 4·|q - a|² (exact; the factor 4
// is applied in integers, so nothing overflows or rounds). The locality of a rung in min-angle's
// excuse (properties/check.h): |ap| <= 2|aq| is compare_twice_distance(a, p, q) <= 0.
int compare_twice_distance(const Point& a, const Point& p, const Point& q);

// --- The tolerance for constructed points -------------------------------------------------
// DESIGN.md: constructed points are the only inexact step, and a check involving one states
// its tolerance. This is the one tolerance the checkers grant: a Steiner point at the crossing
// of two segments is the exact intersection rounded to doubles (half an ulp per coordinate),
// and a piece of a segment split there may bend across a near-crossing segment and get a
// Steiner point of its own, a few ulps further. 2^-40·M is about 4000 ulps of the largest
// coordinate: generous for rounding and a few levels of bending, yet tiny against any real
// geometry; the absolute 2^-1060 covers subnormal coordinates, whose ulp is 2^-1074.
// kToleranceText is that statement for reason strings and notes: every text that relies on the
// tolerance quotes it.
inline constexpr std::string_view kToleranceText =
    "T = 2^-40·M + 2^-1060, M the largest |coordinate| of the segment's ends and the point";

// Whether p lies within T of the closed segment [a, b] (a == b: of the point a), with
// T = 2^-40·M + 2^-1060 and M = max |coordinate| among a, b, p. Exact: squared distances are
// compared in integers, no square root and no rounding.
bool within_tolerance(const Point& a, const Point& b, const Point& p);

// The same test with M = max |coordinate| of p alone: p is near [a, b] for its own size. Not a
// tolerance any checker grants (a segment's Steiner points may be far smaller than its ends); a
// search uses it to try first the vertices that lie on the segment up to rounding, before those
// only within T of it because the segment is large.
bool within_own_tolerance(const Point& a, const Point& b, const Point& p);

// The ray from v in direction (w1 - v) + (w2 - v) — strictly inside the angle w1 v w2 when that
// angle is strictly between 0 and π — followed from v up to (and including) its crossing with
// the line through p and q: whether it meets the closed segment [s0, s1] at a point other than
// v. std::invalid_argument when the direction is zero or the ray does not cross that line at a
// point strictly in front of v.
bool ray_meets_segment(const Point& v, const Point& w1, const Point& w2, const Point& s0,
                       const Point& s1, const Point& p, const Point& q);

}  // namespace circumspect::oracle
