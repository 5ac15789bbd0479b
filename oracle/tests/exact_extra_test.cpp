// The exact helpers and the certified angle comparison, against integer facts: Pell-equation
// near-misses of tan 30° and tan 60°, right and 45° angles, areas one ulp from the bound.
#include "oracle/exact_extra.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>

#include "oracle/angle_bound.h"

using circumspect::Point;
namespace oracle = circumspect::oracle;
using Order = oracle::AngleBound::Order;

TEST_CASE("dot_sign and segments_intersect are exact", "[oracle][exact-extra]") {
  CHECK(oracle::dot_sign({0, 0}, {1, 0}, {0, 0}, {0, 1}) == 0);
  CHECK(oracle::dot_sign({0, 0}, {1, 0}, {5, 5}, {6, 5 + 1e300}) == 1);
  CHECK(oracle::dot_sign({0, 0}, {1, 1e-300}, {0, 0}, {-1e-300, 1}) == 0);
  double e = std::ldexp(1.0, -30);  // 1 + e is exact; the dot product is e² = 2^-60
  CHECK(oracle::dot_sign({0, 0}, {1, e}, {0, 0}, {-e, 1 + e}) == 1);
  CHECK(oracle::segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  CHECK(oracle::segments_intersect({0, 0}, {2, 2}, {1, 1}, {5, 0}));        // endpoint on segment
  CHECK_FALSE(oracle::segments_intersect({0, 0}, {2, 2}, {3, 3}, {4, 4}));  // collinear, apart
  CHECK(oracle::segments_intersect({0, 0}, {2, 2}, {2, 2}, {4, 4}));        // collinear, touching
  CHECK_FALSE(oracle::segments_intersect({0, 0}, {1, 0}, {0, e}, {1, e}));
  CHECK(oracle::segments_intersect({1, 1}, {1, 1}, {0, 0}, {2, 2}));  // a point on it
}

TEST_CASE("compare_twice_area is exact at the bound", "[oracle][exact-extra]") {
  CHECK(oracle::compare_twice_area({0, 0}, {2, 0}, {0, 1}, 1) == 0);
  CHECK(oracle::compare_twice_area({0, 0}, {2, 0}, {0, std::nextafter(1.0, 2.0)}, 1) == 1);
  CHECK(oracle::compare_twice_area({0, 0}, {2, 0}, {0, 1}, std::nextafter(1.0, 2.0)) == -1);
  CHECK(oracle::compare_twice_area({0, 0}, {0, 1}, {2, 0}, 0) == -1);  // clockwise: negative
  CHECK(oracle::compare_twice_area({0, 0}, {1e300, 0}, {0, 1e300}, 1e300) == 1);
  double tiny = std::ldexp(1.0, -1074);
  CHECK(oracle::compare_twice_area({0, 0}, {tiny, 0}, {0, tiny}, 0) == 1);
}

namespace {

// Convergents p/q of √3 (p² − 3q² = ±1 or ±2), alternating around √3, up to 2^50.
std::vector<std::pair<int64_t, int64_t>> sqrt3_convergents() {
  std::vector<std::pair<int64_t, int64_t>> out;
  int64_t p0 = 1, q0 = 1, p1 = 2, q1 = 1;  // [1; 1, 2, 1, 2, ...]
  out.push_back({p0, q0});
  out.push_back({p1, q1});
  for (int k = 0; p1 < (int64_t(1) << 50); ++k) {
    int64_t a = (k % 2 == 0) ? 2 : 1;
    int64_t p2 = a * p1 + p0, q2 = a * q1 + q0;
    out.push_back({p2, q2});
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
  }
  return out;
}

}  // namespace

TEST_CASE("AngleBound decides angles that approach 30 and 60 degrees", "[oracle][angle]") {
  oracle::AngleBound b30(30), b60(60), b120(120);
  for (auto [p, q] : sqrt3_convergents()) {
    __int128 diff = __int128(p) * p - 3 * __int128(q) * q;  // > 0 ⟺ p/q > √3
    REQUIRE(diff != 0);
    Point o{0, 0}, x{1, 0};
    // tan φ = q/p at the origin: above 30° ⟺ q/p > 1/√3 ⟺ 3q² > p².
    CHECK(b30.compare(o, x, {double(p), double(q)}) == (diff < 0 ? Order::above : Order::below));
    // tan φ = p/q: above 60° ⟺ p/q > √3.
    CHECK(b60.compare(o, x, {double(q), double(p)}) == (diff > 0 ? Order::above : Order::below));
    // φ = 180° − atan(p/q): above 120° ⟺ atan(p/q) < 60° ⟺ p/q < √3.
    CHECK(b120.compare(o, x, {-double(q), double(p)}) == (diff < 0 ? Order::above : Order::below));
  }
}

TEST_CASE("AngleBound is exact at 45 and 90 degrees", "[oracle][angle]") {
  Point o{0, 0};
  oracle::AngleBound b45(45), b90(90), b135(135);
  CHECK(b45.compare(o, {1, 0}, {1, 1}) == Order::equal);
  CHECK(b45.compare(o, {3, 0}, {7, 7}) == Order::equal);
  CHECK(b45.compare(o, {1, 0}, {1, std::nextafter(1.0, 2.0)}) == Order::above);
  CHECK(b45.compare(o, {1, 0}, {1, std::nextafter(1.0, 0.0)}) == Order::below);
  CHECK(b90.compare(o, {1, 0}, {0, 5}) == Order::equal);
  CHECK(b90.compare(o, {1, 0}, {-1e-300, 5}) == Order::above);
  CHECK(b90.compare(o, {1, 0}, {1e-300, 5}) == Order::below);
  CHECK(b135.compare(o, {1, 0}, {-1, 1}) == Order::equal);
  CHECK(b135.compare(o, {1, 0}, {-1, std::nextafter(1.0, 0.0)}) == Order::above);
  CHECK(b45.compare(o, o, {1, 1}) == Order::below);  // degenerate: no angle
}

TEST_CASE("AngleBound agrees with atan2 away from the bound", "[oracle][angle]") {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1), deg(0.5, 179.5);
  for (int i = 0; i < 300; ++i) {
    double bound = deg(rng);
    oracle::AngleBound b(bound);
    for (int k = 0; k < 20; ++k) {
      Point a{u(rng), u(rng)}, p{u(rng), u(rng)}, q{u(rng), u(rng)};
      double ux = p.x - a.x, uy = p.y - a.y, vx = q.x - a.x, vy = q.y - a.y;
      double phi = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 / M_PI;
      if (std::abs(phi - bound) < 1e-9) continue;
      CHECK(b.compare(a, p, q) == (phi > bound ? Order::above : Order::below));
    }
  }
  CHECK_THROWS_AS(oracle::AngleBound(0), std::invalid_argument);
  CHECK_THROWS_AS(oracle::AngleBound(180), std::invalid_argument);
  CHECK_THROWS_AS(oracle::AngleBound(NAN), std::invalid_argument);
}

TEST_CASE("within_tolerance is exact at T = 2^-40·M + 2^-1060", "[oracle][exact-extra]") {
  const double t40 = std::ldexp(1.0, -40);
  // M = 1: T = 2^-40 + 2^-1060 lies strictly between the double 2^-40 and the next one.
  CHECK(oracle::within_tolerance({0, 0}, {1, 0}, {0.5, 0}));
  CHECK(oracle::within_tolerance({0, 0}, {1, 0}, {0.5, t40}));
  CHECK(oracle::within_tolerance({0, 0}, {1, 0}, {0.5, -t40}));
  CHECK_FALSE(oracle::within_tolerance({0, 0}, {1, 0}, {0.5, std::nextafter(t40, 1.0)}));
  // Past an end the distance is to the end point: 2^-41·√2 < T, 2^-40·√2 > T.
  const double t41 = std::ldexp(1.0, -41);
  CHECK(oracle::within_tolerance({0, 0}, {1, 0}, {1 + t41, t41}));
  CHECK_FALSE(oracle::within_tolerance({0, 0}, {1, 0}, {1 + t40, t40}));
  CHECK_FALSE(oracle::within_tolerance({0, 0}, {1, 0}, {-t40, t40}));
  CHECK(oracle::within_tolerance({0, 0}, {1, 0}, {-t40, 0}));
  // On the segment's line but past its end by 1000·2^-40: the closed segment, not the line.
  CHECK_FALSE(oracle::within_tolerance({0, 0}, {1, 0}, {1 + 1000 * t40, 0}));
  // Large coordinates: M = 2^1000, T = 2^960 + 2^-1060.
  const double big = std::ldexp(1.0, 1000), t960 = std::ldexp(1.0, 960);
  CHECK(oracle::within_tolerance({0, 0}, {big, 0}, {big / 2, t960}));
  CHECK_FALSE(oracle::within_tolerance({0, 0}, {big, 0}, {big / 2, std::nextafter(t960, big)}));
  CHECK(oracle::within_tolerance({-big, -big}, {big, big}, {0, t960}));
  // Subnormals: the absolute term. A point (a == b) at distance 2^-1060 is within; one ulp
  // (2^-1074) further is not, as 2^-40·M adds only about 2^-1100.
  const double s = std::ldexp(1.0, -1060), ulp = std::ldexp(1.0, -1074);
  CHECK(oracle::within_tolerance({0, 0}, {0, 0}, {s, 0}));
  CHECK_FALSE(oracle::within_tolerance({0, 0}, {0, 0}, {s + ulp, 0}));
  CHECK(oracle::within_tolerance({ulp, 0}, {ulp, 0}, {ulp, 0}));
  // Symmetric in a and b, and exact on a slanted segment.
  CHECK(oracle::within_tolerance({7, 3}, {0, 0}, {35.0 / 12, 1.25}));
  CHECK_FALSE(oracle::within_tolerance({7, 3}, {0, 0}, {35.0 / 12, 1.25 + std::ldexp(1.0, -20)}));
}

TEST_CASE("within_own_tolerance scales with the point alone", "[oracle][exact-extra]") {
  // A segment of size 2^7 near the origin: T is about 2^-33 for every point, yet a point at
  // 2^-1000 is near the segment for its own size only within about 2^-1040.
  const Point a{128, 128}, b{0, 0};
  const double tiny = std::ldexp(1.0, -1000), off = std::ldexp(1.0, -1030);
  CHECK(oracle::within_tolerance(a, b, {tiny, tiny + off}));
  CHECK_FALSE(oracle::within_own_tolerance(a, b, {tiny, tiny + off}));
  CHECK(oracle::within_own_tolerance(a, b, {tiny, tiny}));
  // M = |p| = 2^-1000 (p on the axis): T = 2^-1040 + 2^-1060 at the bound and one ulp past it.
  const double t1040 = std::ldexp(1.0, -1040);
  CHECK(oracle::within_own_tolerance({0, 0}, {1, 0}, {tiny, t1040}));
  CHECK_FALSE(
      oracle::within_own_tolerance({0, 0}, {1, 0}, {tiny, t1040 + std::ldexp(1.0, -1059)}));
  // Large coordinates: at the middle of [0, 2^1000] the point's own M is 2^999, so T = 2^959.
  const double big = std::ldexp(1.0, 1000), t959 = std::ldexp(1.0, 959);
  CHECK(oracle::within_own_tolerance({0, 0}, {big, 0}, {big / 2, t959}));
  CHECK_FALSE(oracle::within_own_tolerance({0, 0}, {big, 0}, {big / 2, 2 * t959}));
  CHECK(oracle::within_tolerance({0, 0}, {big, 0}, {big / 2, 2 * t959}));
}

TEST_CASE("within_tolerance agrees with long double far from the bound", "[oracle][exact-extra]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), lg(-44, -36);
  int inside = 0, outside = 0;
  for (int k = 0; k < 2000; ++k) {
    Point a{u(rng), u(rng)}, b{u(rng), u(rng)};
    double t = 0.2 + 0.6 * (u(rng) + 1) / 2;  // the foot of the perpendicular, inside
    long double nx = -(b.y - a.y), ny = b.x - a.x, len = std::sqrt(nx * nx + ny * ny);
    double d = std::ldexp(1.0, int(lg(rng)));
    Point p{double(a.x + t * (b.x - a.x) + d * nx / len),
            double(a.y + t * (b.y - a.y) + d * ny / len)};
    long double m = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y),
                              std::abs(p.x), std::abs(p.y)});
    long double dist = std::abs(((long double)p.x - a.x) * nx + ((long double)p.y - a.y) * ny) / len;
    long double tol = std::ldexp(m, -40);
    if (dist < 0.99L * tol) {
      CHECK(oracle::within_tolerance(a, b, p));
      ++inside;
    } else if (dist > 1.01L * tol) {
      CHECK_FALSE(oracle::within_tolerance(a, b, p));
      ++outside;
    }
  }
  CHECK(inside > 300);
  CHECK(outside > 300);
}

TEST_CASE("compare_distances is exact", "[oracle][exact-extra]") {
  CHECK(oracle::compare_distances({0, 0}, {1, 0}, {0, 1}) == 0);
  CHECK(oracle::compare_distances({0, 0}, {1, 0}, {0, std::nextafter(1.0, 2.0)}) == -1);
  CHECK(oracle::compare_distances({0, 0}, {0, std::nextafter(1.0, 2.0)}, {1, 0}) == 1);
  const double tiny = std::ldexp(1.0, -1074);
  CHECK(oracle::compare_distances({0, 0}, {tiny, 0}, {0, 2 * tiny}) == -1);
  CHECK(oracle::compare_distances({1e300, 0}, {0, 0}, {2e300, 0}) == 0);
}

TEST_CASE("compare_twice_distance is exact within one ulp of |ap| = 2|aq|",
          "[oracle][exact-extra]") {
  const Point o{0, 0};
  // At the bound, and one ulp of either length beyond it, both ways.
  CHECK(oracle::compare_twice_distance(o, {2, 0}, {0, 1}) == 0);
  CHECK(oracle::compare_twice_distance(o, {std::nextafter(2.0, 3.0), 0}, {0, 1}) == 1);
  CHECK(oracle::compare_twice_distance(o, {std::nextafter(2.0, 0.0), 0}, {0, 1}) == -1);
  CHECK(oracle::compare_twice_distance(o, {2, 0}, {0, std::nextafter(1.0, 2.0)}) == -1);
  CHECK(oracle::compare_twice_distance(o, {2, 0}, {0, std::nextafter(1.0, 0.0)}) == 1);
  // A slanted 3-4-5 pair away from the origin: |ap| = 10, |aq| = 5 exactly.
  const Point a{7, -3};
  CHECK(oracle::compare_twice_distance(a, {17, -3}, {10, 1}) == 0);
  CHECK(oracle::compare_twice_distance(a, {10, 1}, {17, -3}) == -1);
  CHECK(oracle::compare_twice_distance(a, {17, std::nextafter(-3.0, 0.0)}, {10, 1}) == 1);
  CHECK(oracle::compare_twice_distance(a, {17, -3}, {10, std::nextafter(1.0, 2.0)}) == -1);
  // The extremes: 4·|aq|² would overflow doubles at 2^1022 and underflow at 2^-1074.
  const double big = std::ldexp(1.0, 1022), tiny = std::ldexp(1.0, -1074);
  CHECK(oracle::compare_twice_distance(o, {0, 2 * big}, {big, 0}) == 0);
  CHECK(oracle::compare_twice_distance(o, {0, std::nextafter(2 * big, 0.0)}, {big, 0}) == -1);
  CHECK(oracle::compare_twice_distance(o, {2 * tiny, 0}, {0, tiny}) == 0);
  CHECK(oracle::compare_twice_distance(o, {3 * tiny, 0}, {0, tiny}) == 1);
  CHECK(oracle::compare_twice_distance(o, {tiny, tiny}, {0, tiny}) == -1);  // √2 < 2
  CHECK(oracle::compare_twice_distance(o, o, o) == 0);
}

TEST_CASE("ray_meets_segment follows the ray up to the line, exactly", "[oracle][exact-extra]") {
  // From the origin along (1,1) + (1,-1) = (2, 0), up to the line x = 4.
  const Point v{0, 0}, w1{1, 1}, w2{1, -1}, p{4, -1}, q{4, 1};
  auto meets = [&](Point s0, Point s1) { return oracle::ray_meets_segment(v, w1, w2, s0, s1, p, q); };
  CHECK(meets({2, -1}, {2, 1}));          // across it
  CHECK_FALSE(meets({5, -1}, {5, 1}));    // beyond the line
  CHECK(meets({4, -1}, {4, 1}));          // on the line: included
  CHECK_FALSE(meets({-1, -1}, {-1, 1}));  // behind v
  CHECK_FALSE(meets({2, 0.5}, {2, 1}));   // beside it
  CHECK(meets({2, 0}, {2, 1}));           // an end on the ray
  CHECK_FALSE(meets({0, -1}, {0, 1}));    // only through v itself
  CHECK_FALSE(meets({0, 0}, {3, 3}));     // from v, off the ray
  CHECK(meets({1, 0}, {3, 0}));           // along the ray
  CHECK_FALSE(meets({-3, 0}, {-1, 0}));   // along the line, behind
  CHECK_FALSE(meets({-1, 0}, {0, 0}));    // along the line, ending at v
  CHECK(meets({-1, 0}, {0.5, 0}));        // along the line, through v onto the ray
  CHECK_FALSE(meets({5, 0}, {6, 0}));     // along the line, past the line x = 4
  CHECK(meets({4, 0}, {6, 0}));           // along the line, from the line x = 4 on
  // A near miss one ulp from the ray, at 2^-1074 scale.
  const double e = std::ldexp(1.0, -1074);
  CHECK_FALSE(meets({2, e}, {3, e}));
  CHECK(meets({2, e}, {3, -e}));
  CHECK_THROWS_AS(oracle::ray_meets_segment(v, w1, {-1, -1}, {2, -1}, {2, 1}, p, q),
                  std::invalid_argument);  // zero direction
  CHECK_THROWS_AS(oracle::ray_meets_segment(v, w1, w2, {2, -1}, {2, 1}, {-4, -1}, {-4, 1}),
                  std::invalid_argument);  // the line is behind
  CHECK_THROWS_AS(oracle::ray_meets_segment(v, w1, w2, {2, -1}, {2, 1}, {0, 1}, {4, 1}),
                  std::invalid_argument);  // parallel
}
