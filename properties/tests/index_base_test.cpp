// Expect::index_base: reasons name vertices, triangles, input points and segments as the user's
// files number them (base 1 for Triangle's default), while Violation::triangles/vertices stay
// 0-based Mesh indices; counts in a reason do not shift.
#include <catch2/catch.hpp>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

Report check_in_base(const Input& in, const Mesh& m, unsigned base,
                     Expectation kind = Expectation::dt) {
  Expect e{kind, 0, 0};
  e.index_base = base;
  return properties::check(in, m, e);
}

// The one violation of `property`, which the cases below expect exactly once.
const Violation& only(const Report& r, std::string_view property) {
  const auto v = of(r, property);
  REQUIRE(v.size() == 1);
  return *v[0];
}

}  // namespace

TEST_CASE("index_base: a flipped edge is named in the files' numbering",
          "[properties][index-base]") {
  // The kite's long diagonal (0, 2) is not Delaunay (delaunay_test.cpp).
  auto in = points_input({{0, 0}, {2, -1}, {4, 0}, {2, 1}});
  const Mesh flipped = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
  const Report zero = check_in_base(in, flipped, 0);
  const Report one = check_in_base(in, flipped, 1);
  INFO(dump(zero) << dump(one));
  const Violation& v0 = only(zero, "delaunay");
  const Violation& v1 = only(one, "delaunay");
  CHECK(v0.reason ==
        "edge (0, 2) is not locally Delaunay: vertex 3 is inside the circumcircle of triangle 0 "
        "(0, 1, 2)");
  CHECK(v1.reason ==
        "edge (1, 3) is not locally Delaunay: vertex 4 is inside the circumcircle of triangle 1 "
        "(1, 2, 3)");
  // The lists are Mesh indices whatever the base: the CLI shifts them when it prints them.
  CHECK(v1.triangles == v0.triangles);
  CHECK(v1.vertices == v0.vertices);
  CHECK(flags(one, "delaunay", "edge (1, 3)", {0, 1}, {0, 1, 2, 3}));

  const auto g0 = properties::delaunay_global(in, flipped);
  const auto g1 = properties::delaunay_global(in, flipped, 1);
  REQUIRE(g0.size() == 2);
  REQUIRE(g1.size() == 2);
  CHECK(g0[0].reason == "vertex 3 is strictly inside the circumcircle of triangle 0 (0, 1, 2)");
  CHECK(g1[0].reason == "vertex 4 is strictly inside the circumcircle of triangle 1 (1, 2, 3)");
}

TEST_CASE("index_base: a clockwise triangle is named in the files' numbering",
          "[properties][index-base]") {
  auto in = points_input({{0, 0}, {1, 0}, {0, 1}});
  const Mesh cw = mesh_of(in.points, {{0, 2, 1}});
  const Report zero = check_in_base(in, cw, 0);
  const Report one = check_in_base(in, cw, 1);
  INFO(dump(zero) << dump(one));
  CHECK(only(zero, "valid").reason == "triangle 0 (0, 2, 1) is clockwise");
  CHECK(only(one, "valid").reason == "triangle 1 (1, 3, 2) is clockwise");
  CHECK(only(one, "valid").triangles == std::vector<uint32_t>{0});
}

TEST_CASE("index_base shifts indices, not counts", "[properties][index-base]") {
  SECTION("an out-of-range corner is shown as the file wrote it; the vertex count is not") {
    auto in = points_input(unit_square());
    const Mesh m = mesh_of(in.points, {{0, 1, 2}, {0, 2, 5}});
    const Report one = check_in_base(in, m, 1);
    INFO(dump(one));
    CHECK(flags(one, "valid", "triangle 2 (1, 3, 6): vertex index 6 out of range (4 vertices)",
                {1}));
  }
  SECTION("an edge in three triangles keeps its count") {
    auto in = points_input({{0, 0}, {2, 0}, {1, 1}, {1, 2}, {1, -1}});
    const Mesh m = mesh_of(in.points, {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}});
    const Report one = check_in_base(in, m, 1);
    INFO(dump(one));
    CHECK(flags(one, "valid", "edge (1, 2) is in 3 triangles", {0, 1, 2}, {0, 1}));
  }
  SECTION("an input point is a vertex number") {
    // The square's centre (input point 4, the file's 5) is in no triangle.
    auto in = points_input({{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}});
    const Mesh m = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
    CHECK(flags(check_in_base(in, m, 0), "vertices", "input point 4 is not a vertex", {}, {4}));
    CHECK(flags(check_in_base(in, m, 1), "vertices", "input point 5 is not a vertex", {}, {4}));
  }
  SECTION("a segment is numbered as the .poly's records, its ends as vertices") {
    Input in{unit_square(), {{0, 2}}, {}};
    const Mesh m = mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}});
    const Report zero = check_in_base(in, m, 0, Expectation::cdt);
    const Report one = check_in_base(in, m, 1, Expectation::cdt);
    INFO(dump(zero) << dump(one));
    CHECK(flags(zero, "constraints", "segment 0 (0, 2) is missing: edge (1, 3) crosses it", {0},
                {0, 2, 1, 3}));
    CHECK(flags(one, "constraints", "segment 1 (1, 3) is missing: edge (2, 4) crosses it", {0},
                {0, 2, 1, 3}));
  }
}

TEST_CASE("index_base: same_subdivision names the region's first vertex in the base",
          "[properties][index-base]") {
  auto in = points_input({{0, 0}, {2, -1}, {4, 0}, {2, 1}});
  const Mesh good = mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}});
  const Mesh fewer = mesh_of(in.points, {{0, 1, 3}});
  const auto v0 = properties::same_subdivision(in, good, fewer);
  const auto v1 = properties::same_subdivision(in, good, fewer, 1);
  REQUIRE(v0.size() == 1);
  REQUIRE(v1.size() == 1);
  CHECK(v0[0].reason.find("3 vertices, first 1)") != std::string::npos);
  CHECK(v1[0].reason.find("3 vertices, first 2)") != std::string::npos);
  CHECK(v1[0].vertices == v0[0].vertices);
}
