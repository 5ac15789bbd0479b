// euler: counts that a valid triangulation must satisfy, per component and, for point sets,
// T = 2n − b − 2 and E = 3n − b − 3.
#include <catch2/catch.hpp>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

TEST_CASE("euler holds on triangulations with collinear hull points", "[properties][euler]") {
  std::vector<Point> p;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 3; ++j) p.push_back({double(i), double(j)});
  auto in = points_input(p);
  auto r = check_as(in, mesh_of(p, delaunay_of(p)));
  INFO(dump(r));
  CHECK(r.ok());
  CHECK(ran(r, "euler"));
}

TEST_CASE("euler flags a gap and a disconnected point-set mesh", "[properties][euler]") {
  SECTION("two separate triangles") {
    auto in = points_input({{0, 0}, {1, 0}, {0, 1}, {3, 0}, {4, 0}, {3, 1}});
    auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {3, 4, 5}}));
    INFO(dump(r));
    CHECK(flags(r, "euler", "2 components", {1}));
    CHECK(flags(r, "euler", "T = 2n - b - 2"));
  }
  SECTION("a missing interior triangle keeps V - E + F = 2 - B but breaks T = 2n - b - 2") {
    auto in = points_input({{0, 0}, {10, 0}, {5, 10}, {4, 3}, {6, 3}, {5, 4.5}});
    auto tris = delaunay_of(in.points);
    std::erase_if(tris, [](const Triangle& t) { return t[0] > 2 && t[1] > 2 && t[2] > 2; });
    auto r = check_as(in, mesh_of(in.points, tris));
    INFO(dump(r));
    CHECK(of(r, "euler").size() == 1);
    CHECK(flags(r, "euler", "T = 6, E = 12 with n = 6 vertices and b = 6"));
  }
}

TEST_CASE("euler accepts a component with a hole (V - E + F = 0)", "[properties][euler]") {
  Input in{{{0, 0}, {6, 0}, {6, 6}, {0, 6}, {2, 2}, {4, 2}, {4, 4}, {2, 4}},
           {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}},
           {{3, 3}}};
  auto tris = delaunay_of(in.points);
  std::erase_if(tris, [](const Triangle& t) { return t[0] >= 4 && t[1] >= 4 && t[2] >= 4; });
  auto r = check_as(in, mesh_of(in.points, tris), Expectation::cdt);
  INFO(dump(r));
  CHECK(ran(r, "euler"));
  CHECK(of(r, "euler").empty());
}
