// delaunay: a flipped edge is flagged with both triangles and all four vertices; every
// Delaunay triangulation of cocircular points passes; the local check agrees with the global
// brute-force witness on random triangulations, Delaunay or not.
#include <catch2/catch.hpp>
#include <random>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

// A kite whose long diagonal (0, 2) is not Delaunay: 3 lies inside the circle of 0, 1, 2.
std::vector<Point> kite() { return {{0, 0}, {2, -1}, {4, 0}, {2, 1}}; }

}  // namespace

TEST_CASE("delaunay flags a non-Delaunay flipped edge", "[properties][delaunay]") {
  auto in = points_input(kite());
  auto good = check_as(in, mesh_of(in.points, {{0, 1, 3}, {1, 2, 3}}));
  INFO(dump(good));
  CHECK(good.ok());
  auto r = check_as(in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}}));
  INFO(dump(r));
  CHECK(flags(r, "delaunay", "edge (0, 2) is not locally Delaunay", {0, 1}, {0, 1, 2, 3}));
  CHECK(of(r, "delaunay").size() == 1);
  CHECK(of(r, "valid").empty());
  auto global = properties::delaunay_global(in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}}));
  CHECK(global.size() == 2);  // each triangle's circle holds the other's apex
}

TEST_CASE("delaunay accepts both diagonals of a square", "[properties][delaunay]") {
  auto in = points_input(unit_square());
  for (auto tris :
       {std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}}, std::vector<Triangle>{{0, 1, 3}, {1, 2, 3}}}) {
    auto r = check_as(in, mesh_of(in.points, tris));
    INFO(dump(r));
    CHECK(r.ok());
    CHECK(properties::delaunay_global(in, mesh_of(in.points, tris)).empty());
  }
}

TEST_CASE("delaunay accepts any triangulation of a cocircular grid", "[properties][delaunay]") {
  std::vector<Point> p = lattice_points(6);
  auto in = points_input(p);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    auto r = check_as(in, mesh_of(p, random_lattice_diagonals(6, rng)));
    INFO(dump(r));
    CHECK(r.ok());
  }
}

TEST_CASE("delaunay accepts every fan of 36 cocircular lattice points", "[properties][delaunay]") {
  std::vector<Point> p;  // x² + y² = 65², in counter-clockwise order by angle
  for (int x = -65; x <= 65; ++x)
    for (int y = -65; y <= 65; ++y)
      if (x * x + y * y == 65 * 65) p.push_back({double(x), double(y)});
  std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) {
    return std::atan2(a.y, a.x) < std::atan2(b.y, b.x);
  });
  REQUIRE(p.size() == 36);
  auto in = points_input(p);
  for (uint32_t apex : {0u, 7u, 20u}) {
    std::vector<Triangle> fan;
    for (uint32_t k = 1; k + 1 < 36; ++k)
      fan.push_back({apex, (apex + k) % 36, (apex + k + 1) % 36});
    auto r = check_as(in, mesh_of(p, fan));
    INFO(dump(r));
    CHECK(r.ok());
  }
}

TEST_CASE("local and global Delaunay checks agree on random triangulations",
          "[properties][delaunay]") {
  std::mt19937_64 rng(5);
  int non_delaunay = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // Small lattices make cocircular and collinear subsets common.
    std::uniform_int_distribution<int> coord(0, 3 + trial % 9), count(3, 40);
    std::vector<Point> p(count(rng));
    for (auto& q : p) q = {double(coord(rng)), double(coord(rng))};
    auto in = points_input(p);
    auto tris = sweep_triangulation(p);
    Mesh before = mesh_of(p, tris);
    auto r = check_as(in, before);
    bool local_ok = of(r, "delaunay").empty();
    bool global_ok = properties::delaunay_global(in, before).empty();
    INFO(dump(r));
    CHECK(local_ok == global_ok);
    non_delaunay += !local_ok;
    make_delaunay(p, tris);
    Mesh after = mesh_of(p, tris);
    auto r2 = check_as(in, after);
    INFO(dump(r2));
    CHECK(r2.ok());
    CHECK(properties::delaunay_global(in, after).empty());
  }
  CHECK(non_delaunay > 100);  // the sweep really produced non-Delaunay meshes to catch
}
