// The intersection construction against rationals (Boost, independent of the GMP code under
// test): each coordinate must be the double nearest the exact meeting point, ties to even.
#include <catch2/catch.hpp>

#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "predicates/kernel.h"

namespace {

using circumspect::Point;
using circumspect::predicates::Exact;
using circumspect::predicates::Naive;
using circumspect::predicates::Robust;
using Q = boost::multiprecision::cpp_rational;

struct Exact2 {
  Q x, y;
};

Exact2 meeting_point(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Q ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y), dx(d.x), dy(d.y);
  const Q oa = (dx - cx) * (ay - cy) - (dy - cy) * (ax - cx);
  const Q ob = (dx - cx) * (by - cy) - (dy - cy) * (bx - cx);
  return {(oa * bx - ob * ax) / (oa - ob), (oa * by - ob * ay) / (oa - ob)};
}

// Whether r is the double nearest v (ties to the even mantissa).
bool nearest(double r, const Q& v) {
  const double up = std::nextafter(r, std::numeric_limits<double>::infinity());
  const double down = std::nextafter(r, -std::numeric_limits<double>::infinity());
  const Q e = abs(Q(r) - v);
  const Q eu = abs(Q(up) - v), ed = abs(Q(down) - v);
  if (e > eu || e > ed) return false;
  auto even = [](double x) {
    int exp = 0;
    const double m = std::frexp(x, &exp);
    return std::fmod(std::ldexp(m, 53), 2.0) == 0;
  };
  if ((e == eu && !even(r)) || (e == ed && !even(r))) return false;
  return true;
}

template <class K>
void require_nearest(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Point s = K::intersection(a, b, c, d);
  const Exact2 x = meeting_point(a, b, c, d);
  INFO("a=(" << a.x << "," << a.y << ") b=(" << b.x << "," << b.y << ") c=(" << c.x << ","
             << c.y << ") d=(" << d.x << "," << d.y << ")");
  CHECK(nearest(s.x, x.x));
  CHECK(nearest(s.y, x.y));
}

double random_double(std::mt19937_64& rng, int lo_exp, int hi_exp) {
  std::uniform_real_distribution<double> m(-1.0, 1.0);
  std::uniform_int_distribution<int> e(lo_exp, hi_exp);
  return std::ldexp(m(rng), e(rng));
}

}  // namespace

TEST_CASE("intersection is correctly rounded for Robust and Exact", "[predicates][construct]") {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 3000; ++i) {
    // Scales from deep subnormal to near overflow, and mixed within one input.
    const int lo = i % 3 == 0 ? -1070 : i % 3 == 1 ? -30 : 900;
    const int hi = i % 3 == 0 ? -1000 : i % 3 == 1 ? 30 : 1000;
    Point a{random_double(rng, lo, hi), random_double(rng, lo, hi)};
    Point b{random_double(rng, lo, hi), random_double(rng, lo, hi)};
    Point c{random_double(rng, lo, hi), random_double(rng, lo, hi)};
    Point d{random_double(rng, lo, hi), random_double(rng, lo, hi)};
    if (Exact::orient2d(c, d, a) == Exact::orient2d(c, d, b) &&
        Exact::orient2d(c, d, a) == 0)
      continue;
    try {
      require_nearest<Robust>(a, b, c, d);
      require_nearest<Exact>(a, b, c, d);
    } catch (const std::domain_error&) {
      // Parallel lines: the precondition; checked below.
    }
  }
}

TEST_CASE("intersection of crossing segments stays in both bounding boxes",
          "[predicates][construct]") {
  // A crossing an ulp from an endpoint, and a tie: x = 1 + 2^-53 exactly lies halfway between
  // 1 and its successor, and rounds to the even 1.
  const Point a{0, 0}, b{2 + std::ldexp(1.0, -51), 2}, c{0, 2}, d{2, 0};
  const Point s = Robust::intersection(a, b, c, d);
  CHECK(s.x >= 0);
  CHECK(s.x <= b.x);
  require_nearest<Robust>(a, b, c, d);
  const Point tie = Exact::intersection({1 + std::ldexp(1.0, -52), -1}, {1, 1}, {-5, 0}, {5, 0});
  // The exact x is 1 + 2^-53: halfway; ties to even gives 1.
  CHECK(tie.x == 1.0);
  CHECK(tie.y == 0.0);
  CHECK(Exact::intersection({-1, -1}, {1, 1}, {-1, 1}, {1, -1}).x == 0.0);
}

TEST_CASE("intersection rejects parallel lines", "[predicates][construct]") {
  CHECK_THROWS_AS(Robust::intersection({0, 0}, {1, 1}, {0, 1}, {1, 2}), std::domain_error);
  CHECK_THROWS_AS(Exact::intersection({0, 0}, {1, 1}, {2, 2}, {3, 3}), std::domain_error);
  CHECK_THROWS_AS(Naive::intersection({0, 0}, {1, 1}, {0, 1}, {1, 2}), std::domain_error);
}
