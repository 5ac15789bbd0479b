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
#include <cstdint>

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

template <std::size_t N>
std::array<mpz_class, N> to_integers(const std::array<double, N>& v) {
  std::array<Dyadic, N> d;
  int e0 = INT_MAX;
  for (std::size_t i = 0; i < N; ++i) {
    d[i] = to_dyadic(v[i]);
    if (d[i].mantissa != 0) e0 = std::min(e0, d[i].exponent);
  }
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

}  // namespace circumspect::predicates::detail
