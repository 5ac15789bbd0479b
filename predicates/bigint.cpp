// Stage 3: exact signs in arbitrary-precision integers (GMP), for any finite doubles.
//
// A finite double is m · 2^e with an integer |m| < 2^53 (read from its bits; subnormals have
// e = -1074). Scaling every coordinate by 2^-e0, e0 the least exponent among them, makes them all
// integers; the determinants are homogeneous, so their signs are unchanged, and integer
// arithmetic has no rounding. Used only when the coordinates' exponent spread is too wide for
// the expansion stage, e.g. the least subnormal beside DBL_MAX.

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <gmpxx.h>

#include "predicates/detail/exact_eval.h"

namespace circumspect::predicates::detail {
namespace {

struct Dyadic {
  int64_t mantissa;  // odd, or zero
  int exponent;
};

Dyadic to_dyadic(double v) {
  const uint64_t bits = std::bit_cast<uint64_t>(v);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  uint64_t m = bits & ((uint64_t{1} << 52) - 1);
  int e = -1074;
  if (biased != 0) {
    m |= uint64_t{1} << 52;
    e = biased - 1075;
  }
  if (m == 0) return {0, 0};
  const int zeros = std::countr_zero(m);  // keep the integers as short as possible
  m >>= zeros;
  const int64_t signed_m = (bits >> 63) ? -static_cast<int64_t>(m) : static_cast<int64_t>(m);
  return {signed_m, e + zeros};
}

// The coordinates as integers times 2^e0, e0 their least exponent (0 when all are zero),
// which goes to *exponent when asked.
template <std::size_t N>
std::array<mpz_class, N> to_integers(const std::array<double, N>& v, long* exponent = nullptr) {
  std::array<Dyadic, N> d;
  int e0 = INT_MAX;
  for (std::size_t i = 0; i < N; ++i) {
    d[i] = to_dyadic(v[i]);
    if (d[i].mantissa != 0) e0 = std::min(e0, d[i].exponent);
  }
  if (exponent) *exponent = e0 == INT_MAX ? 0 : e0;
  std::array<mpz_class, N> out;
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = static_cast<long>(d[i].mantissa);
    if (d[i].mantissa != 0) {
      mpz_mul_2exp(out[i].get_mpz_t(), out[i].get_mpz_t(),
                   static_cast<mp_bitcnt_t>(d[i].exponent - e0));
    }
  }
  return out;
}

// num/den · 2^e0 rounded to the nearest double, ties to even. The caller guarantees the value
// is within the range of finite doubles (a point inside the bounding box of finite points).
double round_quotient(mpz_class num, mpz_class den, long e0) {
  if (num == 0) return 0.0;
  const bool negative = (sgn(num) < 0) != (sgn(den) < 0);
  num = abs(num);
  den = abs(den);
  // A quotient of 56 or 57 bits: more than the 53 kept, so the bits below decide the rounding,
  // and the remainder says whether anything nonzero lies beyond them.
  const long s = 56 + static_cast<long>(mpz_sizeinbase(den.get_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(num.get_mpz_t(), 2));
  if (s >= 0)
    mpz_mul_2exp(num.get_mpz_t(), num.get_mpz_t(), static_cast<mp_bitcnt_t>(s));
  else
    mpz_mul_2exp(den.get_mpz_t(), den.get_mpz_t(), static_cast<mp_bitcnt_t>(-s));
  mpz_class q, r;
  mpz_tdiv_qr(q.get_mpz_t(), r.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  const bool sticky = r != 0;
  const long e = e0 - s;  // value = (q + r/den) · 2^e
  const long bits = static_cast<long>(mpz_sizeinbase(q.get_mpz_t(), 2));
  // The result's ulp: 2^(e + bits - 53) for a normal double, never below the least subnormal.
  const long ulp = std::max(e + bits - 53, -1074L);
  const long shift = ulp - e;  // >= 3
  mpz_class m;
  mpz_tdiv_q_2exp(m.get_mpz_t(), q.get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
  const bool half = mpz_tstbit(q.get_mpz_t(), static_cast<mp_bitcnt_t>(shift - 1)) != 0;
  bool below_half_nonzero = sticky;
  if (!below_half_nonzero)
    below_half_nonzero = mpz_scan1(q.get_mpz_t(), 0) < static_cast<mp_bitcnt_t>(shift - 1);
  if (half && (below_half_nonzero || mpz_odd_p(m.get_mpz_t()))) ++m;
  // m <= 2^53, exactly representable; scaling by 2^ulp is exact because m · 2^ulp is a double.
  const double magnitude = std::ldexp(m.get_d(), static_cast<int>(ulp));
  return negative ? -magnitude : magnitude;
}


}  // namespace

int orient2d_bigint(const Point& a, const Point& b, const Point& c) {
  const auto v = to_integers<6>({a.x, a.y, b.x, b.y, c.x, c.y});
  const mpz_class acx = v[0] - v[4], acy = v[1] - v[5];
  const mpz_class bcx = v[2] - v[4], bcy = v[3] - v[5];
  const mpz_class det = acx * bcy - acy * bcx;
  return sgn(det);
}

int incircle_bigint(const Point& a, const Point& b, const Point& c, const Point& d) {
  const auto v = to_integers<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  const mpz_class adx = v[0] - v[6], ady = v[1] - v[7];
  const mpz_class bdx = v[2] - v[6], bdy = v[3] - v[7];
  const mpz_class cdx = v[4] - v[6], cdy = v[5] - v[7];
  const mpz_class alift = adx * adx + ady * ady;
  const mpz_class blift = bdx * bdx + bdy * bdy;
  const mpz_class clift = cdx * cdx + cdy * cdy;
  const mpz_class det = alift * (bdx * cdy - bdy * cdx) + blift * (cdx * ady - cdy * adx) +
                        clift * (adx * bdy - ady * bdx);
  return sgn(det);
}

// With every coordinate an integer (scaled by 2^-e0), oa = orient2d(c, d, a) and
// ob = orient2d(c, d, b) are integers, orient2d(c, d, ·) is affine along ab, and it vanishes at
// (oa·b - ob·a) / (oa - ob): one exact quotient per coordinate, rounded once.
Point intersection_bigint(const Point& a, const Point& b, const Point& c, const Point& d) {
  const std::array<double, 8> coords{a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  long e0 = 0;
  const auto v = to_integers<8>(coords, &e0);
  const mpz_class dcx = v[6] - v[4], dcy = v[7] - v[5];
  const mpz_class oa = dcx * (v[1] - v[5]) - dcy * (v[0] - v[4]);
  const mpz_class ob = dcx * (v[3] - v[5]) - dcy * (v[2] - v[4]);
  const mpz_class den = oa - ob;
  if (den == 0) throw std::domain_error("intersection: the lines are parallel");
  return {round_quotient(oa * v[2] - ob * v[0], den, e0),
          round_quotient(oa * v[3] - ob * v[1], den, e0)};
}

}  // namespace circumspect::predicates::detail
