#include "oracle/exact.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include <boost/multiprecision/cpp_int.hpp>

namespace circumspect::oracle {
namespace {

using boost::multiprecision::cpp_int;

// A finite double is exactly mantissa · 2^exponent with an odd integer mantissa of at most 53
// bits (or zero). Odd mantissas keep the common-exponent integers below as small as they can be.
struct Dyadic {
  int64_t mantissa;
  int exponent;
};

Dyadic decompose(double v) {
  if (v == 0) return {0, 0};
  int e = 0;
  double m = std::frexp(v, &e);  // v = m · 2^e, 0.5 <= |m| < 1, exact
  // m · 2^53 is an integer for every double, subnormals included.
  auto mantissa = static_cast<int64_t>(std::ldexp(m, 53));
  int zeros = std::countr_zero(static_cast<uint64_t>(mantissa < 0 ? -mantissa : mantissa));
  return {mantissa / (int64_t{1} << zeros), e - 53 + zeros};
}

// The coordinates as integers at one common exponent e0 (the least among the nonzero values):
// value_i = integer_i · 2^e0, and every sign below is invariant under that positive scaling.
// `bits` bounds the magnitude of every integer: |integer_i| < 2^bits.
template <std::size_t N>
struct CommonExponent {
  std::array<Dyadic, N> d;
  int e0 = 0;
  int bits = 0;
};

template <std::size_t N>
CommonExponent<N> common_exponent(const std::array<double, N>& values) {
  CommonExponent<N> c;
  bool any = false;
  for (std::size_t i = 0; i < N; ++i) {
    c.d[i] = decompose(values[i]);
    if (c.d[i].mantissa == 0) continue;
    c.e0 = any ? std::min(c.e0, c.d[i].exponent) : c.d[i].exponent;
    any = true;
  }
  for (const Dyadic& x : c.d) {
    if (x.mantissa == 0) continue;
    uint64_t magnitude = static_cast<uint64_t>(x.mantissa < 0 ? -x.mantissa : x.mantissa);
    c.bits = std::max(c.bits, int(std::bit_width(magnitude)) + (x.exponent - c.e0));
  }
  return c;
}

template <class Int, std::size_t N>
std::array<Int, N> integers(const CommonExponent<N>& c) {
  std::array<Int, N> out;
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = Int(c.d[i].mantissa);
    if (c.d[i].mantissa != 0) out[i] <<= (c.d[i].exponent - c.e0);
  }
  return out;
}

template <class Int>
int sign_of(const Int& v) {
  return (v > 0) - (v < 0);
}

// The determinants, written once and evaluated in one of two integer types: __int128 when the
// magnitudes allow (see the bit budgets at the call sites), cpp_int otherwise. Integer arithmetic
// has no rounding, so the only thing to get right is the formula, and there is one of each.
template <class Int>
Int orient2d_det(const std::array<Int, 6>& v) {
  const Int &ax = v[0], &ay = v[1], &bx = v[2], &by = v[3], &cx = v[4], &cy = v[5];
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

template <class Int>
Int incircle_det(const std::array<Int, 8>& v) {
  // Rows relative to d: det [[adx, ady, adx²+ady²], [bdx, ...], [cdx, ...]].
  Int adx = v[0] - v[6], ady = v[1] - v[7];
  Int bdx = v[2] - v[6], bdy = v[3] - v[7];
  Int cdx = v[4] - v[6], cdy = v[5] - v[7];
  Int alift = adx * adx + ady * ady;
  Int blift = bdx * bdx + bdy * bdy;
  Int clift = cdx * cdx + cdy * cdy;
  return alift * (bdx * cdy - bdy * cdx)    //
         + blift * (cdx * ady - cdy * adx)  //
         + clift * (adx * bdy - ady * bdx);
}

template <class Int>
Int orient3d_lifted_det(const std::array<Int, 8>& v) {
  // The 4×4 matrix with rows (x, y, x²+y², 1), expanded along the last column. Deliberately not
  // reduced to the 3×3 incircle form, so that the two are independent witnesses of each other.
  std::array<std::array<Int, 3>, 4> m;
  for (int r = 0; r < 4; ++r) {
    const Int& x = v[2 * r];
    const Int& y = v[2 * r + 1];
    m[r] = {x, y, x * x + y * y};
  }
  auto det3 = [&](int r0, int r1, int r2) {
    const auto &p = m[r0], &q = m[r1], &s = m[r2];
    return p[0] * (q[1] * s[2] - q[2] * s[1])   //
           - p[1] * (q[0] * s[2] - q[2] * s[0])  //
           + p[2] * (q[0] * s[1] - q[1] * s[0]);
  };
  // Cofactor signs along column 4 (index 3): (-1)^(r+3) for rows r = 0..3 → -, +, -, +.
  return -det3(1, 2, 3) + det3(0, 2, 3) - det3(0, 1, 3) + det3(0, 1, 2);
}

// Bit budgets for __int128 (|value| < 2^127), with |integer| < 2^b:
//   orient2d: differences < 2^(b+1), products < 2^(2b+2), their difference < 2^(2b+3): b <= 62.
//   incircle: lifts and minors < 2^(2b+3), three terms < 2^(4b+6) each, sum < 2^(4b+8): b <= 29.
//   orient3d_lifted: x²+y² < 2^(2b+1), each 3×3 term < 2^(4b+2), a 3×3 < 2^(4b+4), the sum of
//   four < 2^(4b+6): b <= 29 as well.
constexpr int kOrientBits = 62;
constexpr int kCircleBits = 29;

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
  auto v = common_exponent<6>({a.x, a.y, b.x, b.y, c.x, c.y});
  if (v.bits <= kOrientBits) return sign_of(orient2d_det(integers<__int128>(v)));
  return sign_of(orient2d_det(integers<cpp_int>(v)));
}

int exact_incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  auto v = common_exponent<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  if (v.bits <= kCircleBits) return sign_of(incircle_det(integers<__int128>(v)));
  return sign_of(incircle_det(integers<cpp_int>(v)));
}

int exact_orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d) {
  auto v = common_exponent<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  if (v.bits <= kCircleBits) return sign_of(orient3d_lifted_det(integers<__int128>(v)));
  return sign_of(orient3d_lifted_det(integers<cpp_int>(v)));
}

int exact_orient2d_bigint(const Point& a, const Point& b, const Point& c) {
  return sign_of(orient2d_det(integers<cpp_int>(common_exponent<6>({a.x, a.y, b.x, b.y, c.x, c.y}))));
}

int exact_incircle_bigint(const Point& a, const Point& b, const Point& c, const Point& d) {
  return sign_of(incircle_det(
      integers<cpp_int>(common_exponent<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y}))));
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
