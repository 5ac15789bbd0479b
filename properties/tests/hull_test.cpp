// hull: the boundary is the exact convex hull with collinear hull points as vertices; and the
// exact hull itself, against its definition.
#include <catch2/catch.hpp>
#include <random>

#include "oracle/exact.h"
#include "properties/input_points.h"
#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

TEST_CASE("hull flags a missing hull vertex", "[properties][hull]") {
  auto in = points_input({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}});
  // A convex, valid triangulation of points 0, 1, 2, 4 that leaves corner 3 out.
  auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 4}}));
  INFO(dump(r));
  CHECK(of(r, "valid").empty());
  CHECK(flags(r, "hull", "hull vertex 3 is not on the mesh boundary", {}, {3}));
  CHECK(flags(r, "hull", "boundary vertex 4 is not on the convex hull", {}, {4}));
  CHECK(flags(r, "vertices", "input point 3 is not a vertex"));
}

TEST_CASE("hull flags a collinear hull point left off the boundary", "[properties][hull]") {
  auto in = points_input({{0, 0}, {1, 0}, {2, 0}, {1, 1}});
  auto r = check_as(in, mesh_of(in.points, {{0, 2, 3}}));
  INFO(dump(r));
  CHECK(flags(r, "hull", "hull vertex 1 is not on the mesh boundary", {}, {1}));
}

TEST_CASE("hull accepts many collinear hull points", "[properties][hull]") {
  std::vector<Point> p;
  for (int i = 0; i < 20; ++i) {  // the boundary of a 20 × 10 rectangle, every integer point
    p.push_back({double(i), 0});
    p.push_back({double(20 - i), 10});
  }
  for (int j = 0; j < 10; ++j) {
    p.push_back({20, double(j)});
    p.push_back({0, double(10 - j)});
  }
  p.push_back({7.5, 3.25});
  auto in = points_input(p);
  auto r = check_as(in, mesh_of(p, delaunay_of(p)));
  INFO(dump(r));
  CHECK(r.ok());
}

TEST_CASE("the exact hull keeps exactly the points on hull edges", "[properties][hull]") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    std::uniform_int_distribution<int> coord(0, 2 + trial % 6), count(1, 25);
    std::vector<Point> p(count(rng));
    for (auto& q : p) q = {double(coord(rng)), double(coord(rng))};
    auto info = properties::detail::analyze_points(p);
    auto hull = properties::detail::convex_hull(p, info);
    if (info.collinear) {
      CHECK(hull.empty());
      continue;
    }
    // Definition: a distinct point is on the hull boundary iff some line through it and another
    // point has every point on one closed side; the hull lists exactly those, CCW.
    std::vector<uint32_t> expected;
    for (uint32_t i : info.distinct) {
      bool on = false;
      for (uint32_t j : info.distinct) {
        if (j == i) continue;
        bool left = true;
        for (uint32_t k : info.distinct) left = left && oracle::orient2d(p[i], p[j], p[k]) >= 0;
        on = on || left;
      }
      if (on) expected.push_back(i);
    }
    auto sorted = hull;
    std::sort(sorted.begin(), sorted.end());
    std::sort(expected.begin(), expected.end());
    CHECK(sorted == expected);
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const Point &a = p[hull[k]], &b = p[hull[(k + 1) % hull.size()]];
      for (uint32_t q : info.distinct) CHECK(oracle::orient2d(a, b, p[q]) >= 0);
    }
  }
}
