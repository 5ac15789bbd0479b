#pragma once
// Internal to oracle/: doubles as exact integers at one common binary exponent.
//
// Every finite double is mantissa · 2^exponent with an integer mantissa of at most 53 bits, so a
// tuple of doubles is exactly a tuple of integers times 2^e0, e0 the least exponent among the
// nonzero values. Signs of homogeneous polynomials (determinants, dot products) are invariant
// under that positive scaling and can be evaluated in cpp_int without rounding. exact.cpp keeps
// its own copy of this on purpose (it must stay short and standalone); this one serves the
// helpers added after it (exact_extra.cpp, angle_bound.cpp).

#include <algorithm>
#include <array>
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace circumspect::oracle::detail {

using boost::multiprecision::cpp_int;

struct Dyadic {
  int64_t mantissa = 0;
  int exponent = 0;
};

inline Dyadic decompose(double v) {
  if (v == 0) return {0, 0};
  int e = 0;
  double m = std::frexp(v, &e);  // v = m · 2^e, 0.5 <= |m| < 1, exact
  return {static_cast<int64_t>(std::ldexp(m, 53)), e - 53};
}

// The values as integers times 2^e0; `exponent_out` receives e0 (0 when every value is zero).
template <std::size_t N>
std::array<cpp_int, N> to_common_integers(const std::array<double, N>& values,
                                          int* exponent_out = nullptr) {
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
  if (exponent_out) *exponent_out = e0;
  return out;
}

}  // namespace circumspect::oracle::detail
