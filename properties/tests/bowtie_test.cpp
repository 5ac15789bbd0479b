// Bow-ties: a PSLG's kept regions may touch at one vertex (valid.cpp, "split vertices"); a
// point set's triangulation may not. Fans that touch must not overlap.
#include <catch2/catch.hpp>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

// Two triangles at the origin, their six edges as segments.
Input two_triangles(Point b, Point c) {
  Input in = points_input({{0, 0}, {1, 0}, {0, 1}, b, c});
  in.segments = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {3, 4}, {4, 0}};
  return in;
}

}  // namespace

TEST_CASE("bow-tie: two triangles touching at a corner are a valid carved cdt",
          "[properties][valid][bowtie]") {
  auto in = two_triangles({-1, 0}, {0, -1});
  auto m = mesh_of(in.points, {{0, 1, 2}, {0, 3, 4}});
  auto r = check_as(in, m, Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  for (const char* p : {"valid", "vertices", "euler", "constraints", "domain",
                        "constrained-delaunay"})
    CHECK(ran(r, p));
  CHECK(r.skipped.empty());
  // Any vertex numbering and triangle order: the split must not depend on them.
  auto m2 = mesh_of(in.points, {{4, 0, 3}, {2, 0, 1}});
  CHECK(check_as(in, m2, Expectation::cdt).ok());
}

TEST_CASE("bow-tie: a point set's triangulation may not touch itself at a vertex",
          "[properties][valid][bowtie]") {
  auto in = two_triangles({-1, 0}, {0, -1});
  auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 3, 4}}), Expectation::dt);
  INFO(dump(r));
  CHECK(flags(r, "valid", "more than one fan (bow-tie)", {0, 1}, {0}));
  CHECK_FALSE(ran(r, "euler"));
}

TEST_CASE("bow-tie: fans whose sectors overlap at the vertex are flagged",
          "[properties][valid][bowtie]") {
  SECTION("one triangle rotated into the other's sector") {
    auto in = two_triangles({2, 0.5}, {0.5, 2});
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 3, 4}}), Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "valid", "two fans of triangles around vertex 0 overlap", {0, 1}, {0}));
    CHECK_FALSE(ran(r, "domain"));
  }
  SECTION("one sector ends on the ray where the next begins") {
    // (0,0),(1,0),(0,1) and (0,0),(0,2),(-1,1): the edge to (0,1) lies on the edge to (0,2).
    auto in = two_triangles({0, 2}, {-1, 1});
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 3, 4}}), Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "valid", "two fans of triangles around vertex 0 overlap", {0, 1}, {0}));
  }
  SECTION("three fans, the last wrapping past the first") {
    // Sectors [0°, 90°], [120°, 150°] and [200°, 380°): the third covers the first's start.
    Input in = points_input({{0, 0}, {1, 0}, {0, 1}, {-1, 1.7}, {-1, 0.6}, {-1, -0.4},
                             {0, -1}, {1, 0.3}});
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 3, 4}, {0, 5, 6}, {0, 6, 7}}),
                      Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "valid", "two fans of triangles around vertex 0 overlap", {}, {0}));
  }
}

TEST_CASE("bow-tie: the cells of two crossing segments, opposite quadrants kept",
          "[properties][valid][bowtie]") {
  // Segments (-1,0)-(1,0) and (0,-1)-(0,1) cross at the Steiner point (0,0); the hypotenuses
  // close the north-east and south-west quadrants, the other two are carved away.
  Input in = points_input({{-1, 0}, {1, 0}, {0, -1}, {0, 1}});
  in.segments = {{0, 1}, {2, 3}, {1, 3}, {0, 2}};
  Mesh m = mesh_of({{-1, 0}, {1, 0}, {0, -1}, {0, 1}, {0, 0}}, {{4, 1, 3}, {4, 0, 2}});
  auto r = check_as(in, m, Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  CHECK(ran(r, "domain"));
  // With the convex hull kept, the carved quadrants are gaps.
  Expect keep{Expectation::cdt};
  keep.keep_convex_hull = true;
  auto rk = properties::check(in, m, keep);
  INFO(dump(rk));
  CHECK(of(rk, "domain").size() > 0);
}
