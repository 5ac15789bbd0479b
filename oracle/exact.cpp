#include "oracle/exact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include <boost/multiprecision/cpp_int.hpp>

namespace circumspect::oracle {
namespace {

using boost::multiprecision::cpp_int;

// A finite double is exactly mantissa · 2^exponent with an integer mantissa of at most 53 bits.
struct Dyadic {
  int64_t mantissa;
  int exponent;
};

Dyadic decompose(double v) {
  if (v == 0) return {0, 0};
  int e = 0;
  double m = std::frexp(v, &e);  // v = m · 2^e, 0.5 <= |m| < 1, exact
  // m · 2^53 is an integer for every double, subnormals included.
  return {static_cast<int64_t>(std::ldexp(m, 53)), e - 53};
}

// All coordinates as integers scaled by one common power of two 2^-e0 (e0 the least exponent
// among the nonzero values). Every sign below is invariant under that positive scaling.
template <std::size_t N>
std::array<cpp_int, N> to_common_integers(const std::array<double, N>& values) {
  std::array<Dyadic, N> d;
  int e0 = 0;
  bool any = false;
  for (std::size_t i = 0; i < N; ++i) {
    d[i] = decompose(values[i]);
    if (d[i].mantissa != 0) {
      e0 = any ? std::min(e0, d[i].exponent) : d[i].exponent;
      any = true;
    }
  }
  std::array<cpp_int, N> out;
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = d[i].mantissa;
    if (d[i].mantissa != 0) out[i] <<= (d[i].exponent - e0);
  }
  return out;
}

int sign(const cpp_int& v) { return v.sign(); }

// --- The filter -------------------------------------------------------------------------------
// A value with a rigorous bound on its distance to the exact value it stands for: |exact - v| <= e
// (midpoint-radius interval arithmetic). In round-to-nearest, one operation on doubles errs by at
// most u·|result| when the result is normal, and by at most 2^-1075 when it is subnormal
// (addition and subtraction are exact there). So each operation adds u·|v| + eta to the
// propagated bound; eta also absorbs the underflow of the bound's own arithmetic, and the final
// comparison inflates e by 2^-40 to cover the rounding of the bound's arithmetic itself
// (under 2^-46 relative for the ~40 operations of the largest formula here). Overflow anywhere
// makes v or e infinite or NaN, and then the filter declines.
// This is deliberately a different technique from predicates/ (a semi-static bound): the two
// must not share a mistake.
struct Bounded {
  double v, e;
};

constexpr double kUnit = 0x1p-53;
constexpr double kEta = 0x1p-1074;

Bounded exact_value(double x) { return {x, 0}; }
Bounded operator-(Bounded a, Bounded b) {
  double v = a.v - b.v;
  return {v, a.e + b.e + std::fabs(v) * kUnit + kEta};
}
Bounded operator+(Bounded a, Bounded b) {
  double v = a.v + b.v;
  return {v, a.e + b.e + std::fabs(v) * kUnit + kEta};
}
Bounded operator*(Bounded a, Bounded b) {
  double v = a.v * b.v;
  return {v, std::fabs(a.v) * b.e + std::fabs(b.v) * a.e + a.e * b.e + std::fabs(v) * kUnit +
                 2 * kEta};
}

// +1 / -1 when the bound certifies the sign, 0 when it cannot (then the exact path decides).
int certified_sign(Bounded d) {
  double e = d.e * (1 + 0x1p-40) + kEta;
  if (!std::isfinite(d.v) || !std::isfinite(e)) return 0;
  if (d.v > e) return 1;
  if (d.v < -e) return -1;
  return 0;
}

int filtered_orient2d(const Point& a, const Point& b, const Point& c) {
  Bounded ax = exact_value(a.x), ay = exact_value(a.y);
  Bounded bax = exact_value(b.x) - ax, bay = exact_value(b.y) - ay;
  Bounded cax = exact_value(c.x) - ax, cay = exact_value(c.y) - ay;
  return certified_sign(bax * cay - bay * cax);
}

int filtered_incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  Bounded dx = exact_value(d.x), dy = exact_value(d.y);
  Bounded adx = exact_value(a.x) - dx, ady = exact_value(a.y) - dy;
  Bounded bdx = exact_value(b.x) - dx, bdy = exact_value(b.y) - dy;
  Bounded cdx = exact_value(c.x) - dx, cdy = exact_value(c.y) - dy;
  Bounded det = (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) +
                (bdx * bdx + bdy * bdy) * (cdx * ady - cdy * adx) +
                (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
  return certified_sign(det);
}

}  // namespace

namespace detail {

int exact_orient2d(const Point& a, const Point& b, const Point& c) {
  auto v = to_common_integers<6>({a.x, a.y, b.x, b.y, c.x, c.y});
  const cpp_int &ax = v[0], &ay = v[1], &bx = v[2], &by = v[3], &cx = v[4], &cy = v[5];
  // det [[bx-ax, by-ay], [cx-ax, cy-ay]]
  return sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
}

int exact_incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  auto v = to_common_integers<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  // Rows relative to d: det [[adx, ady, adx²+ady²], [bdx, ...], [cdx, ...]].
  cpp_int adx = v[0] - v[6], ady = v[1] - v[7];
  cpp_int bdx = v[2] - v[6], bdy = v[3] - v[7];
  cpp_int cdx = v[4] - v[6], cdy = v[5] - v[7];
  cpp_int alift = adx * adx + ady * ady;
  cpp_int blift = bdx * bdx + bdy * bdy;
  cpp_int clift = cdx * cdx + cdy * cdy;
  cpp_int det = alift * (bdx * cdy - bdy * cdx)   //
                + blift * (cdx * ady - cdy * adx)  //
                + clift * (adx * bdy - ady * bdx);
  return sign(det);
}

int exact_orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d) {
  auto v = to_common_integers<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  // The 4×4 matrix with rows (x, y, x²+y², 1), expanded along the last column. Deliberately not
  // reduced to the 3×3 incircle form, so that the two are independent witnesses of each other.
  std::array<std::array<cpp_int, 3>, 4> m;
  for (int r = 0; r < 4; ++r) {
    const cpp_int& x = v[2 * r];
    const cpp_int& y = v[2 * r + 1];
    m[r] = {x, y, x * x + y * y};
  }
  auto det3 = [&](int r0, int r1, int r2) {
    const auto &p = m[r0], &q = m[r1], &s = m[r2];
    return p[0] * (q[1] * s[2] - q[2] * s[1])  //
           - p[1] * (q[0] * s[2] - q[2] * s[0]) //
           + p[2] * (q[0] * s[1] - q[1] * s[0]);
  };
  // Cofactor signs along column 4 (index 3): (-1)^(r+3) for rows r = 0..3 → -, +, -, +.
  cpp_int det = -det3(1, 2, 3) + det3(0, 2, 3) - det3(0, 1, 3) + det3(0, 1, 2);
  return sign(det);
}

}  // namespace detail

int orient2d(const Point& a, const Point& b, const Point& c) {
  if (int s = filtered_orient2d(a, b, c)) return s;
  return detail::exact_orient2d(a, b, c);
}

int incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  if (int s = filtered_incircle(a, b, c, d)) return s;
  return detail::exact_incircle(a, b, c, d);
}

// The lifted orientation takes no filter: it exists as an independent witness and for the lift
// triangulator's tests, where the exact 4×4 expansion is the point.
int orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d) {
  return detail::exact_orient3d_lifted(a, b, c, d);
}

}  // namespace circumspect::oracle
