// vertices: missing input vertices, Steiner points where none are allowed, duplicates used by
// their second copy, and the degenerate inputs that must produce no triangles.
#include <catch2/catch.hpp>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

TEST_CASE("vertices flags a missing input vertex", "[properties][vertices]") {
  auto p = unit_square();
  p.push_back({0.5, 0.25});
  auto in = points_input(p);
  // A perfectly valid triangulation of the square that ignores point 4.
  auto r = check_as(in, mesh_of(p, {{0, 1, 2}, {0, 2, 3}}));
  INFO(dump(r));
  CHECK(flags(r, "vertices", "input point 4 is not a vertex", {}, {4}));
  CHECK(of(r, "valid").empty());
  // The local Delaunay check cannot see an unused point; the global witness can.
  CHECK(of(r, "delaunay").empty());
  CHECK(flags(properties::delaunay_global(in, mesh_of(p, {{0, 1, 2}, {0, 2, 3}})), "delaunay",
              "vertex 4 is strictly inside", {0}, {4}));
}

TEST_CASE("vertices flags an extra Steiner point unless the expectation allows it",
          "[properties][vertices]") {
  auto in = points_input(unit_square());
  Mesh m = mesh_of(in.points, {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}});
  m.vertices.push_back({0.5, 0.5});
  auto dt = check_as(in, m, Expectation::dt);
  INFO(dump(dt));
  CHECK(flags(dt, "vertices", "extra vertex 4", {}, {4}));
  CHECK(check_as(in, m, Expectation::cdt).violations.size() >= 1);
  auto conf = check_as(in, m, Expectation::conforming);
  INFO(dump(conf));
  CHECK(conf.ok());
  SECTION("an unused Steiner point is flagged even where Steiner points are allowed") {
    m.vertices.push_back({0.25, 0.5});
    CHECK(flags(check_as(in, m, Expectation::conforming), "vertices", "used by no triangle", {},
                {5}));
  }
  SECTION("a Steiner point on an input location is flagged") {
    Mesh n = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
    n.vertices.push_back({1, 1});
    n.triangles = {{0, 1, 4}, {0, 4, 3}};
    auto r = check_as(in, n, Expectation::conforming);
    INFO(dump(r));
    CHECK(flags(r, "vertices", "at the same location", {}, {4}));
  }
}

TEST_CASE("vertices: duplicates are merged onto the first copy", "[properties][vertices]") {
  auto p = unit_square();
  p.push_back({1, 0});     // 4 duplicates 1
  p.push_back({0, 0});     // 5 duplicates 0
  p.push_back({-0.0, 1});  // 6 duplicates 3 (-0 == 0)
  auto in = points_input(p);
  SECTION("a mesh over the first copies passes") {
    auto r = check_as(in, mesh_of(p, {{0, 1, 2}, {0, 2, 3}}));
    INFO(dump(r));
    CHECK(r.ok());
  }
  SECTION("a mesh using a later copy is flagged, and the first copy is then missing") {
    auto r = check_as(in, mesh_of(p, {{0, 4, 2}, {0, 2, 3}}));
    INFO(dump(r));
    CHECK(flags(r, "vertices", "vertex 4 is a duplicate of input point 1", {0}, {4, 1}));
    CHECK(flags(r, "vertices", "input point 1 is not a vertex", {}, {1}));
  }
}

TEST_CASE("vertices flags a mesh whose vertices are not the input's", "[properties][vertices]") {
  auto in = points_input(unit_square());
  Mesh m = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
  m.vertices[1] = {1, 0.5};
  CHECK(flags(check_as(in, m), "vertices", "mesh vertex 1 is not at input point 1", {}, {1}));
  m.vertices.resize(3);
  m.triangles = {{0, 1, 2}};
  CHECK(flags(check_as(in, m), "vertices", "fewer than the input's 4 points"));
}

TEST_CASE("vertices: inputs whose correct mesh has no triangles", "[properties][vertices]") {
  SECTION("all collinear: no triangles passes, any triangle is flagged") {
    auto in = points_input({{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 1}});
    CHECK(check_as(in, mesh_of(in.points, {})).ok());
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}}));
    INFO(dump(r));
    CHECK(flags(r, "vertices", "collinear"));
    CHECK(flags(r, "valid", "zero area"));
  }
  SECTION("fewer than three distinct points") {
    for (auto pts : std::vector<std::vector<Point>>{
             {}, {{1, 2}}, {{1, 2}, {3, 4}}, {{1, 2}, {1, 2}, {1, 2}, {3, 4}}}) {
      auto in = points_input(pts);
      auto r = check_as(in, mesh_of(pts, {}));
      INFO(dump(r));
      CHECK(r.ok());
    }
  }
  SECTION("collinear input, but the mesh adds a Steiner point off the line") {
    auto in = points_input({{0, 0}, {1, 0}, {2, 0}});
    Mesh m = mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}});
    m.vertices.push_back({1, 1});
    auto r = check_as(in, m, Expectation::conforming);
    INFO(dump(r));
    CHECK(flags(r, "vertices", "collinear"));
  }
}
