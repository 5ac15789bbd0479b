// valid: each broken mesh below must be flagged, by name, with the culprit named; the layers
// must skip what cannot be checked. Correct but unusual meshes are in check_test.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

TEST_CASE("valid flags a clockwise triangle", "[properties][valid]") {
  auto in = points_input(unit_square());
  auto r = check_as(in, mesh_of(in.points, {{0, 2, 1}, {0, 2, 3}}));
  INFO(dump(r));
  CHECK(flags(r, "valid", "clockwise", {0}, {0, 1, 2}));
  CHECK_FALSE(ran(r, "delaunay"));  // skipped: not a manifold of CCW triangles
  CHECK_FALSE(r.skipped.empty());
}

TEST_CASE("valid flags a repeated triangle, in any rotation or orientation",
          "[properties][valid]") {
  auto in = points_input(unit_square());
  SECTION("same orientation, rotated") {
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}, {1, 2, 0}}));
    INFO(dump(r));
    CHECK(flags(r, "valid", "repeated triangle", {0, 2}, {0, 1, 2}));
  }
  SECTION("reversed") {
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}, {2, 1, 0}}));
    INFO(dump(r));
    CHECK(flags(r, "valid", "repeated triangle (reversed)", {0, 2}, {0, 1, 2}));
    CHECK(flags(r, "valid", "clockwise", {2}));
  }
}

TEST_CASE("valid flags a missing triangle (a gap inside the hull)", "[properties][valid]") {
  // Three close inner points: their triangle is Delaunay; removing it leaves a hole.
  auto in = points_input({{0, 0}, {10, 0}, {5, 10}, {4, 3}, {6, 3}, {5, 4.5}});
  auto tris = delaunay_of(in.points);
  auto inner = std::find_if(tris.begin(), tris.end(),
                            [](const Triangle& t) { return t[0] > 2 && t[1] > 2 && t[2] > 2; });
  REQUIRE(inner != tris.end());
  REQUIRE(check_as(in, mesh_of(in.points, tris)).ok());
  tris.erase(inner);
  auto r = check_as(in, mesh_of(in.points, tris));
  INFO(dump(r));
  CHECK(flags(r, "valid", "gap", {}, {3, 4, 5}));
  CHECK(flags(r, "euler", "T = 2n - b - 2"));
}

TEST_CASE("valid flags overlapping triangles", "[properties][valid]") {
  SECTION("a fan that winds twice around its centre (every local check passes)") {
    std::vector<Point> p = {{0, 0}};
    for (int k = 0; k < 5; ++k)
      p.push_back({std::cos(2 * std::numbers::pi * k / 5), std::sin(2 * std::numbers::pi * k / 5)});
    // Pentagram: the centre joined to every second pentagon vertex; each angle is 144 degrees.
    auto in = points_input(p);
    Mesh m = mesh_of(p, {{0, 1, 3}, {0, 3, 5}, {0, 5, 2}, {0, 2, 4}, {0, 4, 1}});
    auto r = check_as(in, m);
    INFO(dump(r));
    CHECK(flags(r, "valid", "winds 2 times"));
    CHECK(of(r, "valid").size() == 1);                   // nothing local is wrong
    CHECK(flags(r, "hull", "comes where hull vertex"));  // right vertices, wrong order
    // As a PSLG mesh the same boundary is a self-crossing cycle.
    auto r2 = check_as(in, m, Expectation::cdt);
    INFO(dump(r2));
    CHECK(flags(r2, "valid", "not simple"));
  }
  SECTION("an extra triangle over a fan") {
    auto p = unit_square();
    p.push_back({0.5, 0.5});
    auto in = points_input(p);
    auto r = check_as(in, mesh_of(p, {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 1, 2}}));
    INFO(dump(r));
    CHECK(flags(r, "valid", "directed edge (0, 1) is used by triangles 0 and 4", {0, 4}));
  }
  SECTION("three triangles on one edge") {
    auto in = points_input({{0, 0}, {2, 0}, {1, 1}, {1, -1}, {1, -2}});
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {1, 0, 3}, {1, 0, 4}}));
    INFO(dump(r));
    CHECK(flags(r, "valid", "edge (0, 1) is in 3 triangles", {0, 1, 2}, {0, 1}));
  }
  SECTION("a T-junction: a vertex in the middle of a neighbour's edge") {
    // Triangle 0 spans (0,0)-(2,0); below it two triangles meet at (1,0) on that edge, so the
    // ends of the long edge have two fans each (their triangles share no edge).
    auto in = points_input({{0, 0}, {2, 0}, {1, 1}, {1, 0}, {1, -1}});
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 4, 3}, {3, 4, 1}}));
    INFO(dump(r));
    CHECK(flags(r, "valid", "bow-tie", {0, 1}, {0}));
    CHECK(flags(r, "valid", "bow-tie", {0, 2}, {1}));
  }
}

TEST_CASE("valid flags a degenerate (zero-area) triangle", "[properties][valid]") {
  auto in = points_input({{0, 0}, {1, 0}, {2, 0}, {1, 1}});
  SECTION("three collinear vertices") {
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}}));
    INFO(dump(r));
    CHECK(flags(r, "valid", "zero area (collinear vertices)", {2}, {0, 1, 2}));
  }
  SECTION("a repeated index (fatal: no adjacency can be built)") {
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}, {0, 0, 1}}));
    INFO(dump(r));
    CHECK(flags(r, "valid", "repeats a vertex", {2}));
    CHECK_FALSE(ran(r, "euler"));
  }
  SECTION("two vertices at one location") {
    Mesh m = mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}});
    m.vertices.push_back({1, 1});  // a Steiner copy of vertex 3
    m.triangles.push_back({0, 1, 4});
    auto r = check_as(in, m, Expectation::conforming);
    INFO(dump(r));
    CHECK(of(r, "valid").size() >= 1);
  }
}

TEST_CASE("valid flags an index out of range and skips what needs adjacency",
          "[properties][valid]") {
  auto in = points_input(unit_square());
  auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 7}}));
  INFO(dump(r));
  CHECK(flags(r, "valid", "vertex index 7 out of range (4 vertices)", {1}));
  for (const char* name : {"euler", "hull", "delaunay"}) {
    CHECK_FALSE(ran(r, name));
    bool said = std::any_of(r.skipped.begin(), r.skipped.end(),
                            [&](const std::string& s) { return s.rfind(name, 0) == 0; });
    CHECK(said);
  }
  CHECK(ran(r, "vertices"));
  CHECK(flags(r, "vertices", "input point 3 is not a vertex"));
  // The first index past the end, and the largest one.
  CHECK(flags(check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 4}})), "valid",
              "vertex index 4 out of range", {1}));
  CHECK(flags(check_as(in, mesh_of(in.points, {{UINT32_MAX, 1, 2}})), "valid",
              "vertex index 4294967295 out of range", {0}));
}

TEST_CASE("valid flags a bow-tie vertex", "[properties][valid]") {
  auto in = points_input({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}});
  auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {2, 3, 4}}));
  INFO(dump(r));
  CHECK(flags(r, "valid", "bow-tie", {0, 1}, {2}));
}

TEST_CASE("valid flags a non-finite used coordinate", "[properties][valid]") {
  auto in = points_input(unit_square());
  Mesh m = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
  m.vertices[2].x = NAN;
  auto r = check_as(in, m);
  INFO(dump(r));
  CHECK(flags(r, "valid", "non-finite", {}, {2}));
}

TEST_CASE("valid accepts a PSLG mesh with a hole and rejects nested overlap",
          "[properties][valid]") {
  // Outer square 0..3, inner square 4..7; the ring between them.
  Input in{{{0, 0}, {6, 0}, {6, 6}, {0, 6}, {2, 2}, {4, 2}, {4, 4}, {2, 4}},
           {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}},
           {{3, 3}}};
  auto all = delaunay_of(in.points);
  std::vector<Triangle> ring, inside;
  for (const Triangle& t : all) (t[0] >= 4 && t[1] >= 4 && t[2] >= 4 ? inside : ring).push_back(t);
  REQUIRE(inside.size() == 2);
  auto r = check_as(in, mesh_of(in.points, ring), Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  // An island laid over the ring (a second copy of a ring triangle, shifted to new vertices,
  // would be caught locally; a disjoint island inside the hole is legal, one over the ring not).
  Mesh over = mesh_of(in.points, ring);
  over.vertices.push_back({0.5, 0.5});
  over.vertices.push_back({1.5, 0.5});
  over.vertices.push_back({1, 1.5});
  over.triangles.push_back({8, 9, 10});
  auto r2 = check_as(in, over, Expectation::conforming);
  INFO(dump(r2));
  CHECK(flags(r2, "valid", "covered 2 times", {static_cast<uint32_t>(ring.size())}));
}

TEST_CASE("valid handles a book of many triangles on one edge quickly", "[properties][valid]") {
  // 20000 triangles on edge (0, 1), all counter-clockwise: a pathological overlap that a
  // quadratic duplicate search would take minutes over.
  std::vector<Point> p = {{0, 0}, {1, 0}};
  std::vector<Triangle> tris;
  for (uint32_t i = 0; i < 20000; ++i) {
    p.push_back({0.5, 1.0 + i});
    tris.push_back({0, 1, i + 2});
  }
  tris.push_back({0, 1, 2});  // and one exact repeat
  auto in = points_input(p);
  auto r = check_as(in, mesh_of(p, tris));
  CHECK(flags(r, "valid", "edge (0, 1) is in 20001 triangles"));
  CHECK(flags(r, "valid", "repeated triangle", {0, 20000}));
}
