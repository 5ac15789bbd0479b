// Stages 2-3 behind one entry per predicate: pick the tier from the coordinates' exponents,
// scale into the expansion window when the spread allows (see detail/exact_eval.h), and count
// which tier decided. Also the Exact kernel, which is exactly this with no filter in front.

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>

#include "predicates/detail/exact_eval.h"
#include "predicates/kernel.h"

namespace circumspect::predicates {
namespace detail {
namespace {

// floor(log2 |v|) for a nonzero finite v, subnormals included.
int exponent_of(double v) {
  const int biased = static_cast<int>((std::bit_cast<uint64_t>(v) >> 52) & 0x7ff);
  return biased != 0 ? biased - 1023 : std::ilogb(v);
}

enum class Fit { all_zero, window, too_wide };

// Whether the nonzero coordinates fit window w after scaling by 2^shift; shift = 0 when they
// already fit, which is the common case.
template <std::size_t N>
Fit fit_window(const std::array<double, N>& v, ExponentWindow w, int& shift) {
  int lo = INT_MAX, hi = INT_MIN;
  for (double x : v) {
    if (x == 0) continue;
    const int e = exponent_of(x);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  if (lo == INT_MAX) return Fit::all_zero;
  if (hi - lo > w.hi - w.lo) return Fit::too_wide;
  // Any shift in [w.lo - lo, w.hi - hi] works; take the one closest to 0.
  shift = std::clamp(0, w.lo - lo, w.hi - hi);
  return Fit::window;
}

// p · 2^k, exact: the caller guarantees the results are normal doubles.
Point scaled(const Point& p, int k) { return {std::ldexp(p.x, k), std::ldexp(p.y, k)}; }

}  // namespace

int exact_orient2d(const Point& a, const Point& b, const Point& c) {
  int k = 0;
  switch (fit_window<6>({a.x, a.y, b.x, b.y, c.x, c.y}, kOrient2dWindow, k)) {
    case Fit::all_zero:
      ++tier_counters.expansion;
      return 0;
    case Fit::too_wide:
      ++tier_counters.bigint;
      return orient2d_bigint(a, b, c);
    case Fit::window:
      break;
  }
  ++tier_counters.expansion;
  if (k == 0) return orient2d_expansion(a, b, c);
  return orient2d_expansion(scaled(a, k), scaled(b, k), scaled(c, k));
}

int exact_incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  int k = 0;
  switch (fit_window<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y}, kIncircleWindow, k)) {
    case Fit::all_zero:
      ++tier_counters.expansion;
      return 0;
    case Fit::too_wide:
      ++tier_counters.bigint;
      return incircle_bigint(a, b, c, d);
    case Fit::window:
      break;
  }
  ++tier_counters.expansion;
  if (k == 0) return incircle_expansion(a, b, c, d);
  return incircle_expansion(scaled(a, k), scaled(b, k), scaled(c, k), scaled(d, k));
}

}  // namespace detail

int Exact::orient2d(const Point& a, const Point& b, const Point& c) {
  return detail::exact_orient2d(a, b, c);
}

int Exact::incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  return detail::exact_incircle(a, b, c, d);
}

// The lifted 4×4 determinant equals the incircle determinant as a polynomial: subtracting row
// d from rows a, b, c and expanding along the column of ones leaves the incircle matrix plus
// multiples of its first two columns in the third.
int Exact::orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d) {
  return detail::exact_incircle(a, b, c, d);
}

}  // namespace circumspect::predicates
