// The families must be what they claim: deterministic, of the requested size, finite, and
// degenerate in exactly the way their names promise (checked with the exact oracle).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "fuzz/decode.h"
#include "fuzz/generators.h"
#include "oracle/exact.h"

using namespace circumspect;

namespace {

Input make(const char* family, std::size_t n, uint64_t seed = 1) {
  const fuzz::Family* f = fuzz::find_family(family);
  REQUIRE(f != nullptr);
  return f->generate(n, seed);
}

}  // namespace

TEST_CASE("every family is deterministic, sized and finite", "[fuzz][generators]") {
  REQUIRE(fuzz::families().size() >= 14);
  for (const auto& family : fuzz::families()) {
    INFO(family.name);
    for (std::size_t n : {0, 1, 3, 10, 257}) {
      Input a = family.generate(n, 7), b = family.generate(n, 7);
      CHECK(a.points.size() <= n);
      if (family.name != "lattice-circle" && family.name != "nested-circles") CHECK(a.points.size() == n);
      CHECK(a.points == b.points);
      for (const Point& p : a.points) CHECK((std::isfinite(p.x) && std::isfinite(p.y)));
    }
    if (family.name != "convex")  // convex position is one fixed set, only shuffled
      CHECK(family.generate(50, 1).points != family.generate(50, 2).points);
  }
  CHECK(fuzz::find_family("no-such-family") == nullptr);
}

TEST_CASE("cocircular families are exactly cocircular", "[fuzz][generators]") {
  Input circle = make("lattice-circle", 400);
  CHECK(circle.points.size() == 324);  // r = 5·13·17·29 has 324 lattice points on its circle
  const auto& p = circle.points;
  for (std::size_t i = 3; i < p.size(); ++i) REQUIRE(oracle::incircle(p[0], p[1], p[2], p[i]) == 0);

  Input rects = make("rectangles", 40);
  for (std::size_t i = 0; i + 4 <= rects.points.size(); i += 4) {
    const auto* r = &rects.points[i];
    REQUIRE(oracle::incircle(r[0], r[1], r[2], r[3]) == 0);
  }
}

TEST_CASE("collinear families are exactly collinear", "[fuzz][generators]") {
  Input line = make("collinear", 200);
  const auto& p = line.points;
  std::size_t i = 1;
  while (p[i] == p[0]) ++i;
  for (std::size_t k = 0; k < p.size(); ++k) REQUIRE(oracle::orient2d(p[0], p[i], p[k]) == 0);

  Input hull = make("collinear-hull", 400);
  std::size_t on_side = 0;
  for (const Point& q : hull.points) on_side += (q.x == 0 || q.y == 0 || q.x == 1024 || q.y == 1024);
  CHECK(on_side >= 180);
}

TEST_CASE("near-degenerate and scaled families sit where they claim", "[fuzz][generators]") {
  Input k = make("kettner", 100);
  std::size_t near_half = 0;
  for (const Point& q : k.points) near_half += std::fabs(q.x - 0.5) < 1e-14;
  CHECK(near_half >= 90);

  for (const Point& q : make("tiny", 50).points) CHECK(std::fabs(q.x) < 0x1p-1022);  // subnormal
  double largest = 0;
  for (const Point& q : make("huge", 50).points) largest = std::max({largest, std::fabs(q.x), std::fabs(q.y)});
  CHECK(largest > 1e300);

  Input dup = make("grid-duplicates", 90);
  std::set<std::pair<double, double>> distinct;
  for (const Point& q : dup.points) distinct.insert({q.x, q.y});
  CHECK(distinct.size() < dup.points.size());
}

TEST_CASE("decode_points: any bytes give finite points; '#' text is a .node", "[fuzz][decode]") {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 3000; ++i) {
    std::vector<uint8_t> bytes(rng() % 200);
    for (auto& b : bytes) b = uint8_t(rng());
    auto points = fuzz::decode_points(bytes.data(), bytes.size(), 16);
    REQUIRE(points.size() <= 16);
    for (const Point& q : points) REQUIRE((std::isfinite(q.x) && std::isfinite(q.y)));
  }
  std::string text = "# two points\n2 2 0 0\n1 0x1p-1074 0\n2 -0.5 3\n";
  auto points = fuzz::decode_points(reinterpret_cast<const uint8_t*>(text.data()), text.size(), 16);
  REQUIRE(points.size() == 2);
  CHECK(points[0].x == 0x1p-1074);
  CHECK(points[1] == Point{-0.5, 3});
  std::string broken = "# not a node file\nxyz\n";
  CHECK(fuzz::decode_points(reinterpret_cast<const uint8_t*>(broken.data()), broken.size(), 16).empty());
}
