#pragma once
// Stage 1: the semi-static floating-point filters shared by Naive (its certificate) and Robust.
//
// Each filter evaluates the determinant in plain doubles, exactly as Naive does, and certifies
// its sign when |det| exceeds an error bound B computed from the maxima of the computed
// coordinate differences (CGAL's "semi-static" scheme: a constant times a product of maxima).
//
// Notation: u = 2^-53 (unit roundoff), gamma_k = k·u / (1 - k·u) (Higham, Lemma 3.1: a product
// of k factors (1 + d_i), |d_i| <= u, lies within gamma_k of 1). X are the exact differences,
// x = fl(X) the computed ones, x = X(1 + d), |d| <= u, where no difference overflows (checked:
// an overflowed difference is inf and fails the range test) and a subnormal difference is exact.
//
// orient2d. det = fl(fl(bax·cay) - fl(bay·cax)); D(X) = BAX·CAY - BAY·CAX.
//   Evaluation: each of the 2 monomials passes 2 roundings, |det - D(x)| <= gamma_2 · P(x),
//   P(x) = |bax·cay| + |bay·cax| <= 2·mx·my (mx, my: max |computed x|, |computed y| difference).
//   Differences: each monomial has 2 difference factors, |D(x) - D(X)| <= gamma_2 · P(X) and
//   P(X) <= P(x) / (1 - u)^2.  Total: |det - D(X)| <= (gamma_2 + gamma_2/(1-u)^2) · 2·mx·my
//   = (8u + 24u^2 + O(u^3)) · mx·my.
//   B = fl(fl(C·mx)·my) >= C·mx·my·(1 - u)^2, so C = 8u·(1 + 2^-40) gives B > the error with a
//   relative margin of about 2^-40, which also absorbs the underflow terms below.
//
// incircle. Rows relative to d; det = fl(fl(alift·bc + blift·ca) + clift·ab) with
//   alift = fl(fl(adx^2) + fl(ady^2)), bc = fl(fl(bdx·cdy) - fl(bdy·cdx)) and cyclically.
//   D has 12 monomials, each (a difference)^2 · (an x difference) · (a y difference), so each is
//   at most M^2·mx·my with M = max(mx, my), and P(x) <= 12·M^2·mx·my.
//   Evaluation: each monomial passes at most 7 roundings (square 1, lift sum 1, minor product 1,
//   minor difference 1, lift·minor 1, the two final sums 2): |det - D(x)| <= gamma_7 · P(x).
//   Differences: 4 difference factors per monomial: |D(x) - D(X)| <= gamma_4 · P(x) / (1-u)^4.
//   Total <= (11u + 81u^2 + O(u^3)) · 12·M^2·mx·my = (132u + 972u^2 + ...) · M^2·mx·my.
//   B = fl(fl(fl(fl(C·mx)·my)·M)·M) >= C·M^2·mx·my·(1 - u)^4; C = 132u·(1 + 2^-40).
//
// Range (why the model above holds). The model fl(a∘b) = (a∘b)(1 + d) fails on overflow and on
// underflow. Sums and differences never lose accuracy to underflow (a subnormal sum is exact);
// a product can, with an absolute error of at most 2^-1075 (half the least subnormal).
//   orient2d: require 2^-480 <= min(mx, my) and max(mx, my) <= 2^500. Then products are at most
//   2^1000·(1+u) and det below 2^1002 (no overflow); B >= 2^-50·2^-960 = 2^-1010 is normal (the
//   bound itself is computed without underflow); the two products that can underflow add at
//   most 2·2^-1075·(1+u) <= 2^-65·B, inside the 2^-40 margin.
//   incircle: require 2^-240 <= min(mx, my) and max(mx, my) <= 2^250. Then squares and minors
//   are below 2^502, terms below 2^1003, det below 2^1005; B >= 2^-46·2^-960 = 2^-1006 is normal.
//   An underflow error e <= 2^-1075 in a square or minor product is multiplied by the other
//   factor of its term (at most 2·M^2 or 2·mx·my, times (1+u)^3): relative to B that is at most
//   2^2·e/(C·min(mx,my)^2) <= 2^-547; in a term product it is e <= 2^-69·B. Nine such errors
//   stay far inside the 2^-40 margin.
// Outside the range the filter does not certify, except when every x difference or every y
// difference is zero (fl(p - q) = 0 iff p = q): the points then share an x (or a y) coordinate,
// are collinear, and both determinants are exactly zero. det then has a zero factor in every
// product, so it is 0, or NaN if another difference overflowed to inf; sign_of gives 0 for both.
// NaN never certifies: every comparison with NaN is false.

#include <algorithm>
#include <cmath>

#include "core/types.h"

namespace circumspect::predicates::detail {

inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kOrient2dBound = 8.0 * kUnitRoundoff * (1.0 + 0x1p-40);
inline constexpr double kIncircleBound = 132.0 * kUnitRoundoff * (1.0 + 0x1p-40);
inline constexpr double kOrient2dMin = 0x1p-480, kOrient2dMax = 0x1p500;
inline constexpr double kIncircleMin = 0x1p-240, kIncircleMax = 0x1p250;

struct FilterResult {
  int sign;        // the sign of the plain double evaluation (Naive's answer)
  bool certified;  // true when that sign is provably the exact sign
};

inline int sign_of(double v) { return (v > 0) - (v < 0); }

inline FilterResult orient2d_filter(const Point& a, const Point& b, const Point& c) {
  // Based at a, as in Kettner et al.'s classroom examples (and CGAL), so that Naive
  // reproduces their failures.
  const double bax = b.x - a.x, cax = c.x - a.x;
  const double bay = b.y - a.y, cay = c.y - a.y;
  const double det = bax * cay - bay * cax;
  const double mx = std::max(std::fabs(bax), std::fabs(cax));
  const double my = std::max(std::fabs(bay), std::fabs(cay));
  const double lo = std::min(mx, my), hi = std::max(mx, my);
  if (lo >= kOrient2dMin && hi <= kOrient2dMax) {
    const double bound = kOrient2dBound * mx * my;
    return {sign_of(det), std::fabs(det) > bound};
  }
  return {sign_of(det), lo == 0};
}

inline FilterResult incircle_filter(const Point& a, const Point& b, const Point& c,
                                    const Point& d) {
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double bc = bdx * cdy - bdy * cdx;
  const double ca = cdx * ady - cdy * adx;
  const double ab = adx * bdy - ady * bdx;
  const double det = (alift * bc + blift * ca) + clift * ab;
  const double mx = std::max(std::max(std::fabs(adx), std::fabs(bdx)), std::fabs(cdx));
  const double my = std::max(std::max(std::fabs(ady), std::fabs(bdy)), std::fabs(cdy));
  const double lo = std::min(mx, my), hi = std::max(mx, my);
  if (lo >= kIncircleMin && hi <= kIncircleMax) {
    const double bound = kIncircleBound * mx * my * hi * hi;
    return {sign_of(det), std::fabs(det) > bound};
  }
  return {sign_of(det), lo == 0};
}

}  // namespace circumspect::predicates::detail
