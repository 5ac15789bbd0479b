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
