// The brute-force Delaunay subdivision against facts known without it: one region for
// cocircular points, the cells of a square lattice, and, for random integer points, regions
// that tile the hull exactly (areas in exact integer arithmetic) with empty circles.
#include "oracle/brute_force.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "oracle/exact.h"

using circumspect::Point;
namespace oracle = circumspect::oracle;

namespace {

// Twice the signed area of a polygon with integer coordinates, exactly.
int64_t twice_area(const std::vector<Point>& p, const std::vector<uint32_t>& poly) {
  int64_t s = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point &a = p[poly[i]], &b = p[poly[(i + 1) % poly.size()]];
    s += int64_t(a.x) * int64_t(b.y) - int64_t(a.y) * int64_t(b.x);
  }
  return s;
}

// Twice the area of the convex hull, by gift wrapping over integer points (independent of the
// oracle's hull code in properties/).
int64_t twice_hull_area(const std::vector<Point>& p) {
  std::vector<Point> hull, pts = p;
  std::sort(pts.begin(), pts.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  auto cross = [](const Point& o, const Point& a, const Point& b) {
    return int64_t(a.x - o.x) * int64_t(b.y - o.y) - int64_t(a.y - o.y) * int64_t(b.x - o.x);
  };
  for (int pass = 0; pass < 2; ++pass) {
    std::size_t base = hull.size();
    for (const Point& q : pts) {
      while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), q) <= 0)
        hull.pop_back();
      hull.push_back(q);
    }
    hull.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  int64_t s = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point &a = hull[i], &b = hull[(i + 1) % hull.size()];
    s += int64_t(a.x) * int64_t(b.y) - int64_t(a.y) * int64_t(b.x);
  }
  return s;
}

}  // namespace

TEST_CASE("brute force: a square is one region of four", "[oracle][brute-force]") {
  std::vector<Point> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  auto regions = oracle::brute_force_delaunay_regions(square);
  REQUIRE(regions.size() == 1);
  CHECK(regions[0] == std::vector<uint32_t>{0, 1, 2, 3});
  // Listed out of order, the region is still counter-clockwise from its least index.
  std::vector<Point> shuffled = {{1, 1}, {0, 0}, {0, 1}, {1, 0}};
  CHECK(oracle::brute_force_delaunay_regions(shuffled) ==
        std::vector<std::vector<uint32_t>>{{0, 2, 1, 3}});
}

TEST_CASE("brute force: a regular lattice gives its unit cells", "[oracle][brute-force]") {
  std::vector<Point> p;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i) p.push_back({double(i), double(j)});
  auto regions = oracle::brute_force_delaunay_regions(p);
  CHECK(regions.size() == 12);
  for (const auto& r : regions) {
    CHECK(r.size() == 4);
    CHECK(twice_area(p, r) == 2);
  }
  // A triangular lattice: every region is a unit triangle.
  std::vector<Point> tri;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) tri.push_back({2.0 * i + (j % 2), 2.0 * j});
  for (const auto& r : oracle::brute_force_delaunay_regions(tri)) CHECK(r.size() == 3);
}

TEST_CASE("brute force: 36 cocircular lattice points are one region", "[oracle][brute-force]") {
  std::vector<Point> p;
  for (int x = -65; x <= 65; ++x)
    for (int y = -65; y <= 65; ++y)
      if (x * x + y * y == 65 * 65) p.push_back({double(x), double(y)});
  std::shuffle(p.begin(), p.end(), std::mt19937_64(4));
  p.push_back({0, 0});  // the centre, then a lone region per hull edge fans to it
  auto regions = oracle::brute_force_delaunay_regions(p);
  CHECK(regions.size() == 36);
  p.pop_back();
  regions = oracle::brute_force_delaunay_regions(p);
  REQUIRE(regions.size() == 1);
  CHECK(regions[0].size() == 36);
  CHECK(regions[0][0] == 0);
  for (std::size_t i = 0; i < 36; ++i)
    CHECK(oracle::orient2d(p[regions[0][i]], p[regions[0][(i + 1) % 36]],
                           p[regions[0][(i + 2) % 36]]) > 0);
}

TEST_CASE("brute force: duplicates merge onto the first copy, degenerate inputs have no regions",
          "[oracle][brute-force]") {
  std::vector<Point> p = {{0, 0}, {2, 0}, {0, 0}, {1, 3}, {2, 0}};
  auto regions = oracle::brute_force_delaunay_regions(p);
  CHECK(regions == std::vector<std::vector<uint32_t>>{{0, 1, 3}});
  CHECK(oracle::brute_force_delaunay_regions({}).empty());
  CHECK(oracle::brute_force_delaunay_regions({{1, 1}, {1, 1}, {2, 2}}).empty());
  CHECK(oracle::brute_force_delaunay_regions({{0, 0}, {1, 1}, {3, 3}, {-2, -2}}).empty());
}

TEST_CASE("brute force: random regions tile the hull and have empty circles",
          "[oracle][brute-force]") {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 60; ++trial) {
    std::uniform_int_distribution<int> coord(-20, 20), count(3, 45);
    std::vector<Point> p(count(rng));
    for (auto& q : p) q = {double(coord(rng)), double(coord(rng))};
    auto regions = oracle::brute_force_delaunay_regions(p);
    int64_t sum = 0;
    for (const auto& r : regions) {
      sum += twice_area(p, r);
      CHECK(twice_area(p, r) > 0);
      for (const Point& q : p)  // no point strictly inside a region's circle
        CHECK(oracle::incircle(p[r[0]], p[r[1]], p[r[2]], q) <= 0);
    }
    CHECK(sum == twice_hull_area(p));
    auto tris = oracle::fan_triangulate(regions);
    for (const auto& t : tris) CHECK(oracle::orient2d(p[t[0]], p[t[1]], p[t[2]]) > 0);
  }
}

TEST_CASE("brute force: generic random points give triangles, T = 2n - h - 2",
          "[oracle][brute-force]") {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> p(50);
  for (auto& q : p) q = {u(rng), u(rng)};
  auto regions = oracle::brute_force_delaunay_regions(p);
  std::size_t hull = 0;  // points with an empty closed half-plane: hull vertices
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool on = false;
    for (std::size_t j = 0; j < p.size() && !on; ++j) {
      if (j == i) continue;
      bool all = true;
      for (const Point& q : p) all = all && oracle::orient2d(p[i], p[j], q) >= 0;
      on = all;
    }
    hull += on;
  }
  for (const auto& r : regions) CHECK(r.size() == 3);
  CHECK(regions.size() == 2 * p.size() - hull - 2);
}
