// same-subdivision: meshes that differ only inside cocircular regions are the same answer;
// anything else is a difference, reported with the first region that differs.
#include <catch2/catch.hpp>
#include <random>

#include "oracle/brute_force.h"
#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

TEST_CASE("same-subdivision: the two diagonals of a square agree",
          "[properties][same-subdivision]") {
  auto in = points_input(unit_square());
  Mesh a = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}}),
       b = mesh_of(in.points, {{1, 2, 3}, {3, 0, 1}});
  CHECK(properties::same_subdivision(in, a, b).empty());
}

TEST_CASE("same-subdivision flags two different subdivisions", "[properties][same-subdivision]") {
  auto in = points_input({{0, 0}, {2, -1}, {4, 0}, {2, 1}});
  Mesh good = mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}});
  Mesh flipped = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
  auto v = properties::same_subdivision(in, good, flipped);
  INFO(dump(v));
  REQUIRE(v.size() == 1);
  CHECK(v[0].property == "same-subdivision");
  CHECK(v[0].triangles.size() == 1);
  CHECK(v[0].vertices.size() == 3);
  CHECK(v[0].reason.find("is not a region of mesh") != std::string::npos);
  SECTION("a missing triangle is a difference too") {
    Mesh fewer = mesh_of(in.points, {{0, 1, 3}});
    CHECK(flags(properties::same_subdivision(in, good, fewer), "same-subdivision",
                "a region of mesh A", {1}, {1, 2, 3}));
  }
  SECTION("an invalid mesh is reported, not crashed on") {
    Mesh bad = mesh_of(in.points, {{0, 1, 9}});
    CHECK(flags(properties::same_subdivision(in, good, bad), "same-subdivision",
                "mesh B has a triangle index out of range"));
  }
}

TEST_CASE("same-subdivision: random diagonals of a lattice agree, a non-cocircular flip does not",
          "[properties][same-subdivision]") {
  const uint32_t N = 5;
  std::vector<Point> p = lattice_points(N);
  auto in = points_input(p);
  std::mt19937_64 rng(3);
  auto random_diagonals = [&] { return random_lattice_diagonals(N, rng); };
  Mesh first = mesh_of(p, random_diagonals());
  for (int k = 0; k < 10; ++k)
    CHECK(properties::same_subdivision(in, first, mesh_of(p, random_diagonals())).empty());
  auto regions = oracle::brute_force_delaunay_regions(p);
  CHECK(regions.size() == N * N);
  CHECK(properties::same_subdivision(in, first, mesh_of(p, oracle::fan_triangulate(regions)))
            .empty());
}

TEST_CASE("same-subdivision agrees with the brute-force oracle on random inputs",
          "[properties][same-subdivision]") {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 150; ++trial) {
    std::uniform_int_distribution<int> coord(0, 2 + trial % 8), count(3, 30);
    std::vector<Point> p(count(rng));
    for (auto& q : p) q = {double(coord(rng)), double(coord(rng))};
    auto in = points_input(p);
    Mesh ours = mesh_of(p, delaunay_of(p));
    Mesh oracle_mesh = mesh_of(p, oracle::fan_triangulate(oracle::brute_force_delaunay_regions(p)));
    auto r = check_as(in, oracle_mesh);
    INFO(dump(r));
    CHECK(r.ok());
    auto v = properties::same_subdivision(in, ours, oracle_mesh);
    INFO(dump(v));
    CHECK(v.empty());
    // And a non-Delaunay triangulation of the same points differs, when there is one.
    Mesh sweep = mesh_of(p, sweep_triangulation(p));
    bool sweep_delaunay = check_as(in, sweep).ok();
    CHECK(properties::same_subdivision(in, sweep, oracle_mesh).empty() == sweep_delaunay);
  }
}

// Found by fuzz_differential under UBSan (corpus/fuzz_differential/few-points.node): meshes
// without triangles made the edge matching offset a null bucket pointer.
TEST_CASE("same-subdivision: meshes without triangles", "[properties][same-subdivision]") {
  auto collinear = points_input({{0, 0}, {1, 1}, {2, 2}});
  Mesh empty = mesh_of(collinear.points, {});
  CHECK(properties::same_subdivision(collinear, empty, empty).empty());
  auto in = points_input(unit_square());
  Mesh two = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
  Mesh none = mesh_of(in.points, {});
  CHECK_FALSE(properties::same_subdivision(in, two, none).empty());
  CHECK_FALSE(properties::same_subdivision(in, none, two).empty());
}

// Two cdt meshes of one crossing input may round its Steiner point differently: a few ulps
// apart they are one point (the tolerance of check.h), 2^-20 apart they are not.
TEST_CASE("same-subdivision: Steiner points within tolerance are one point",
          "[properties][same-subdivision]") {
  Input in{{{0, 0}, {7, 3}, {0, 3}, {5, 0}}, {{0, 1}, {2, 3}}, {}};
  const Point s{35.0 / 12, 1.25};  // the crossing, rounded
  auto with = [&](Point steiner, bool extra) {
    Mesh m = mesh_of(in.points, {{0, 3, 4}, {3, 1, 4}, {1, 2, 4}, {2, 0, 4}});
    // B may number its Steiner points differently: an unused one first.
    if (extra) {
      m.vertices.push_back({100, 100});
      for (auto& t : m.triangles)
        for (auto& v : t)
          if (v == 4) v = 5;
    }
    m.vertices.push_back(steiner);
    return m;
  };
  const Mesh a = with(s, false);
  const Point ulp{std::nextafter(s.x, 10.0), std::nextafter(s.y, 0.0)};
  CHECK(properties::same_subdivision(in, a, with(ulp, false)).empty());
  CHECK(properties::same_subdivision(in, a, with(ulp, true)).empty());
  CHECK(properties::same_subdivision(in, with(ulp, true), a).empty());  // either way round
  auto apart = properties::same_subdivision(in, a, with({s.x, s.y + std::ldexp(1.0, -20)}, false));
  INFO(dump(apart));
  CHECK(flags(apart, "same-subdivision", "is not a region of mesh"));
  SECTION("the nearest of several candidates") {
    Mesh two = a;  // A has a second Steiner point 2 ulps the other way, unused
    two.vertices.push_back({std::nextafter(std::nextafter(s.x, 0.0), 0.0), s.y});
    CHECK(properties::same_subdivision(in, two, with(ulp, false)).empty());
    Mesh swapped = two;  // now the far one is the used one: B's point maps to the unused one
    std::swap(swapped.vertices[4], swapped.vertices[5]);
    CHECK_FALSE(properties::same_subdivision(in, swapped, with(ulp, false)).empty());
  }
}
