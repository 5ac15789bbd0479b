// constraints and constrained-delaunay: segments present whole or as collinear chains, missing
// ones flagged with the edge that crosses them; constraint edges exempt from local Delaunay.
// These inputs are point sets with a few constraints, so their domain is the convex hull
// (keep_convex_hull; by Triangle's default the outside would reach every triangle).
#include <catch2/catch.hpp>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

TEST_CASE("constraints flags a missing constraint", "[properties][constraints]") {
  Input in{unit_square(), {{0, 2}}, {}};
  auto good = check_hull_domain(in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}}), Expectation::cdt);
  INFO(dump(good));
  CHECK(good.ok());
  auto r = check_as(in, mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}}), Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "constraints", "segment 0 (0, 2) is missing: edge (1, 3) crosses it", {0},
              {0, 2, 1, 3}));
}

TEST_CASE("constraints flags a constraint crossed by edges", "[properties][constraints]") {
  // Segment 0–3 along y = 0; the Delaunay triangulation joins 1–4 and 2–5 across it.
  Input in{{{0, 0}, {2, 1}, {4, 1}, {6, 0}, {2, -1}, {4, -1}}, {{0, 3}}, {}};
  auto tris = delaunay_of(in.points);
  auto r = check_as(in, mesh_of(in.points, tris), Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "constraints", "segment 0 (0, 3) is missing", {}, {0, 3}));
  const auto v = of(r, "constraints");
  REQUIRE(v.size() == 1);
  CHECK(v[0]->triangles.size() == 1);
  CHECK(v[0]->reason.find("crosses it") != std::string::npos);
}

TEST_CASE("constraints accepts a segment as a chain of collinear subsegments",
          "[properties][constraints]") {
  SECTION("through an input point on it") {
    Input in{{{0, 0}, {1, 1}, {2, 2}, {2, 0}, {0, 2}}, {{0, 2}}, {}};
    auto r = check_hull_domain(in, mesh_of(in.points, {{0, 3, 1}, {3, 2, 1}, {2, 4, 1}, {4, 0, 1}}),
                               Expectation::cdt);
    INFO(dump(r));
    CHECK(r.ok());
  }
  SECTION("through a Steiner point (conforming), which cdt forbids") {
    Input in{unit_square(), {{0, 2}}, {}};
    Mesh m = mesh_of(in.points, {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}});
    m.vertices.push_back({0.5, 0.5});
    auto r = check_hull_domain(in, m, Expectation::conforming);
    INFO(dump(r));
    CHECK(r.ok());
    CHECK(flags(check_as(in, m, Expectation::cdt), "vertices", "extra vertex 4"));
  }
}

TEST_CASE("constraints checks the mesh's own segment list", "[properties][constraints]") {
  Input in{unit_square(), {{0, 2}}, {}};
  Mesh m = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
  m.segments = {{0, 2}, {1, 3}, {0, 1}, {0, 9}};
  auto r = check_as(in, m, Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "constraints", "mesh segment 1 (1, 3) is not an edge of the mesh", {}, {1, 3}));
  CHECK(flags(r, "constraints", "mesh segment 2 (0, 1) does not lie on any input segment"));
  CHECK(flags(r, "constraints", "mesh segment 3 (0, 9) has a vertex index out of range"));
  CHECK(of(r, "constraints").size() == 3);
}

TEST_CASE("constrained-delaunay flags a non-Delaunay unconstrained edge and exempts constraints",
          "[properties][constrained-delaunay]") {
  std::vector<Point> kite = {{0, 0}, {2, -1}, {4, 0}, {2, 1}};
  Mesh flipped = mesh_of(kite, {{0, 1, 2}, {0, 2, 3}});
  auto r = check_as(Input{kite, {}, {}}, flipped, Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "constrained-delaunay", "edge (0, 2) is not locally Delaunay", {0, 1}, {0, 2}));
  auto r2 = check_hull_domain(Input{kite, {{2, 0}}, {}}, flipped, Expectation::cdt);
  INFO(dump(r2));
  CHECK(r2.ok());
  // Conforming does not exempt constraint edges.
  auto r3 = check_as(Input{kite, {{2, 0}}, {}}, flipped, Expectation::conforming);
  CHECK(flags(r3, "delaunay", "edge (0, 2) is not locally Delaunay"));
}
