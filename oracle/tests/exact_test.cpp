// The oracle is checked against facts known independently of any floating-point reasoning:
// integer geometry evaluated in 128-bit integers, exactly cocircular lattice points, and the
// algebraic laws of the determinants.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <bit>
#include <vector>

#include "oracle/exact.h"

using circumspect::Point;
namespace oracle = circumspect::oracle;

namespace {

int sgn(__int128 v) { return (v > 0) - (v < 0); }

// Reference values for small integer coordinates (|v| < 2^20): every product fits in __int128.
int orient_int(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy) {
  return sgn(__int128(bx - ax) * (cy - ay) - __int128(by - ay) * (cx - ax));
}
int incircle_int(const int64_t p[8]) {
  __int128 adx = p[0] - p[6], ady = p[1] - p[7], bdx = p[2] - p[6], bdy = p[3] - p[7];
  __int128 cdx = p[4] - p[6], cdy = p[5] - p[7];
  __int128 al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  return sgn(al * (bdx * cdy - bdy * cdx) + bl * (cdx * ady - cdy * adx) +
             cl * (adx * bdy - ady * bdx));
}

Point scaled(Point p, int k) { return {std::ldexp(p.x, k), std::ldexp(p.y, k)}; }

}  // namespace

TEST_CASE("oracle orient2d agrees with 128-bit integer arithmetic", "[oracle]") {
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<int64_t> coord(-(1 << 20), 1 << 20);
  std::uniform_int_distribution<int64_t> tiny(-3, 3);
  for (int i = 0; i < 20000; ++i) {
    // Small ranges make collinear triples common, so zero is exercised, not just signs.
    auto& d = (i % 2) ? coord : tiny;
    int64_t v[6];
    for (auto& x : v) x = d(rng);
    Point a{double(v[0]), double(v[1])}, b{double(v[2]), double(v[3])}, c{double(v[4]), double(v[5])};
    REQUIRE(oracle::orient2d(a, b, c) == orient_int(v[0], v[1], v[2], v[3], v[4], v[5]));
  }
}

TEST_CASE("oracle incircle and lifted orient3d agree with 128-bit integer arithmetic", "[oracle]") {
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<int64_t> coord(-(1 << 12), 1 << 12);
  std::uniform_int_distribution<int64_t> tiny(-2, 2);
  for (int i = 0; i < 20000; ++i) {
    auto& d = (i % 2) ? coord : tiny;
    int64_t v[8];
    for (auto& x : v) x = d(rng);
    Point p[4];
    for (int k = 0; k < 4; ++k) p[k] = {double(v[2 * k]), double(v[2 * k + 1])};
    int expected = incircle_int(v);
    REQUIRE(oracle::incircle(p[0], p[1], p[2], p[3]) == expected);
    REQUIRE(oracle::orient3d_lifted(p[0], p[1], p[2], p[3]) == expected);
  }
}

TEST_CASE("oracle is exact on cocircular lattice points of x^2+y^2=65^2", "[oracle]") {
  std::vector<Point> circle;
  for (int x = -65; x <= 65; ++x)
    for (int y = -65; y <= 65; ++y)
      if (x * x + y * y == 65 * 65) circle.push_back({double(x), double(y)});
  REQUIRE(circle.size() == 36);
  for (std::size_t i = 0; i + 3 < circle.size(); ++i) {
    const Point &a = circle[i], &b = circle[i + 1], &c = circle[i + 2], &d = circle[i + 3];
    for (int k : {0, -1074 + 8, -600, 600, 1023 - 13}) {
      // Scaling by 2^k is exact for these magnitudes (65 < 2^7), down to subnormals.
      CHECK(oracle::incircle(scaled(a, k), scaled(b, k), scaled(c, k), scaled(d, k)) == 0);
      CHECK(oracle::orient3d_lifted(scaled(a, k), scaled(b, k), scaled(c, k), scaled(d, k)) == 0);
    }
  }
  // The origin is inside, a far point outside; circle points taken counter-clockwise by angle.
  Point a{65, 0}, b{0, 65}, c{-65, 0};
  CHECK(oracle::incircle(a, b, c, {0, 0}) == 1);
  CHECK(oracle::incircle(a, b, c, {0, -66}) == -1);
  CHECK(oracle::incircle(c, b, a, {0, 0}) == -1);
}

TEST_CASE("oracle orient2d sees one-ulp departures from a line", "[oracle]") {
  // Points on y = x are collinear; moving one by a single ulp must be seen, at any scale.
  for (int k : {0, -1000, -1074 + 60, 900}) {
    Point a = scaled({0.5, 0.5}, k), b = scaled({12, 12}, k), c = scaled({24, 24}, k);
    CHECK(oracle::orient2d(a, b, c) == 0);
    Point up{c.x, std::nextafter(c.y, INFINITY)};
    Point down{c.x, std::nextafter(c.y, -INFINITY)};
    CHECK(oracle::orient2d(a, b, up) == 1);
    CHECK(oracle::orient2d(a, b, down) == -1);
  }
  // Mixed magnitudes: the smallest subnormal beside the largest double.
  double tiny = std::numeric_limits<double>::denorm_min();
  double huge = std::numeric_limits<double>::max();
  CHECK(oracle::orient2d({0, 0}, {huge, 0}, {huge, tiny}) == 1);
  CHECK(oracle::orient2d({0, 0}, {huge, 0}, {-huge, -tiny}) == -1);
  CHECK(oracle::orient2d({-huge, -huge}, {huge, huge}, {tiny, tiny}) == 0);
  CHECK(oracle::orient2d({-huge, -huge}, {huge, huge}, {tiny, 0}) == -1);
}

TEST_CASE("oracle laws: permutations flip or keep the sign", "[oracle]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    Point a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)}, d{u(rng), u(rng)};
    int o = oracle::orient2d(a, b, c);
    REQUIRE(oracle::orient2d(b, c, a) == o);
    REQUIRE(oracle::orient2d(b, a, c) == -o);
    int s = oracle::incircle(a, b, c, d);
    REQUIRE(oracle::incircle(b, c, a, d) == s);
    REQUIRE(oracle::incircle(b, a, c, d) == -s);
    REQUIRE(oracle::incircle(a, b, d, c) == -s);
    REQUIRE(oracle::orient3d_lifted(a, b, c, d) == s);
  }
}

namespace {

// Doubles from random bit patterns: every finite double, subnormals and both zeros included.
double random_finite(std::mt19937_64& rng) {
  for (;;) {
    double v = std::bit_cast<double>(rng());
    if (std::isfinite(v)) return v;
  }
}

}  // namespace

TEST_CASE("oracle filter never contradicts the exact path", "[oracle]") {
  namespace detail = circumspect::oracle::detail;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> exponent(-1074, 1023);
  std::uniform_int_distribution<int> ulps(-4, 4);
  auto nudge = [&](double v) {
    for (int k = ulps(rng); k != 0; k += (k > 0 ? -1 : 1))
      v = std::nextafter(v, k > 0 ? INFINITY : -INFINITY);
    return v;
  };
  for (int i = 0; i < 30000; ++i) {
    Point p[4];
    switch (i % 4) {
      case 0:  // generic
        for (auto& q : p) q = {u(rng), u(rng)};
        break;
      case 1:  // one random scale, near-degenerate: a line and a circle perturbed by ulps
        for (int k = 0; k < 4; ++k) {
          double t = u(rng);
          p[k] = (k < 3) ? Point{nudge(t), nudge(t)} : Point{nudge(std::cos(3 * t)), nudge(std::sin(3 * t))};
        }
        if (i % 8 == 1) {
          for (int k = 0; k < 4; ++k) p[k] = {nudge(std::cos(7 * p[k].x)), nudge(std::sin(7 * p[k].x))};
        }
        for (auto& q : p) q = scaled(q, exponent(rng) / 2);
        break;
      case 2:  // any finite doubles
        for (auto& q : p) q = {random_finite(rng), random_finite(rng)};
        break;
      default:  // mixed magnitudes, each coordinate with its own exponent
        for (auto& q : p) q = {std::ldexp(u(rng), exponent(rng)), std::ldexp(u(rng), exponent(rng))};
        break;
    }
    REQUIRE(oracle::orient2d(p[0], p[1], p[2]) == detail::exact_orient2d(p[0], p[1], p[2]));
    REQUIRE(oracle::incircle(p[0], p[1], p[2], p[3]) ==
            detail::exact_incircle(p[0], p[1], p[2], p[3]));
    REQUIRE(detail::exact_orient3d_lifted(p[0], p[1], p[2], p[3]) ==
            detail::exact_incircle(p[0], p[1], p[2], p[3]));
  }
}

TEST_CASE("oracle 128-bit shortcut agrees with cpp_int at and across its bit budgets", "[oracle]") {
  namespace detail = circumspect::oracle::detail;
  std::mt19937_64 rng(5);
  // Integers of up to `bits` bits times one random power of two: the shortcut applies up to 29
  // bits (incircle) and 62 bits (orient2d) and must hand over to cpp_int beyond.
  for (int bits : {3, 28, 29, 30, 31, 61, 62, 63}) {
    std::uniform_int_distribution<int64_t> coord(-(int64_t{1} << (bits - 1)),
                                                 (int64_t{1} << (bits - 1)) - 1);
    std::uniform_int_distribution<int> tiny(-2, 2);
    for (int i = 0; i < 3000; ++i) {
      int k = int(rng() % 200) - 100;
      Point p[4];
      for (auto& q : p) {
        // Mostly extreme values, with some near-equal ones so that zero signs occur.
        int64_t x = (i % 3 == 0) ? (int64_t{1} << (bits - 1)) - 1 - tiny(rng) : coord(rng);
        int64_t y = (i % 5 == 0) ? x : coord(rng);
        // Keep 53-bit mantissas exact: drop low bits of wider integers.
        if (bits > 53) { x >>= (bits - 53); y >>= (bits - 53); }
        q = {std::ldexp(double(x), k), std::ldexp(double(y), k)};
      }
      REQUIRE(detail::exact_orient2d(p[0], p[1], p[2]) == detail::exact_orient2d_bigint(p[0], p[1], p[2]));
      REQUIRE(detail::exact_incircle(p[0], p[1], p[2], p[3]) ==
              detail::exact_incircle_bigint(p[0], p[1], p[2], p[3]));
      REQUIRE(detail::exact_orient3d_lifted(p[0], p[1], p[2], p[3]) ==
              detail::exact_incircle_bigint(p[0], p[1], p[2], p[3]));
    }
  }
  // Mixed exponents: a 53-bit integer beside a small dyadic 2^-s, so the common-exponent
  // integers have about 53 + s bits, from well inside to well past the orient2d budget.
  std::uniform_int_distribution<int64_t> wide(int64_t{1} << 51, (int64_t{1} << 53) - 1);
  for (int s = 0; s < 20; ++s)
    for (int i = 0; i < 500; ++i) {
      double big = double(wide(rng)), small = std::ldexp(double(1 + rng() % 7), -s);
      Point p[4] = {{big, small}, {small, big}, {-big, small}, {big - 2, small + 1}};
      if (i % 2) p[2] = {2 * big, 2 * small};  // collinear with p[0] and the origin only
      REQUIRE(detail::exact_orient2d(p[0], p[1], p[2]) == detail::exact_orient2d_bigint(p[0], p[1], p[2]));
      REQUIRE(detail::exact_incircle(p[0], p[1], p[2], p[3]) ==
              detail::exact_incircle_bigint(p[0], p[1], p[2], p[3]));
    }
  // The largest incircle magnitudes the shortcut takes: corners of the 2^29 box.
  double m = 0x1p29 - 1;
  Point a{m, m}, b{-m, m}, c{-m, -m}, d{m, -m};
  CHECK(detail::exact_incircle(a, b, c, d) == 0);
  CHECK(detail::exact_incircle(a, b, c, {m - 1, -m}) == 1);
  CHECK(detail::exact_incircle(a, b, c, {m + 1, -m}) == -1);
}
