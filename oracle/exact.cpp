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

}  // namespace

int orient2d(const Point& a, const Point& b, const Point& c) {
  auto v = to_common_integers<6>({a.x, a.y, b.x, b.y, c.x, c.y});
  const cpp_int &ax = v[0], &ay = v[1], &bx = v[2], &by = v[3], &cx = v[4], &cy = v[5];
  // det [[bx-ax, by-ay], [cx-ax, cy-ay]]
  return sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
}

int incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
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

int orient3d_lifted(const Point& a, const Point& b, const Point& c, const Point& d) {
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

}  // namespace circumspect::oracle
