// constrained_delaunay_global: the brute-force witness flags a vertex inside a circumcircle
// that the triangle's interior sees, accepts one hidden behind a constraint (the triangle's own
// edge, or a constraint further away that covers the whole view), and agrees with the local
// test on random constrained Delaunay triangulations and on scrambled ones.
#include <catch2/catch.hpp>
#include <random>

#include "oracle/exact.h"
#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

bool names(const std::vector<Violation>& vs, uint32_t triangle, uint32_t vertex) {
  for (const auto& v : vs)
    if (contains(v.triangles, triangle) && !v.vertices.empty() && v.vertices.back() == vertex)
      return true;
  return false;
}

// Triangle 0 = (0,0), (4,0), (2,3): its circumcircle reaches y = -4/3 below the edge (0,0)–(4,0),
// and holds vertex 5 = (2,-1). Below that edge lies the line y = -1/2 from (-10,-1/2) to
// (14,-1/2), whose points outside the circle are vertices 3 and 4; as one segment it hides 5,
// split by an unconstrained piece 6–7 (x from 2.8 to 3.2) it does not: 5 sees the edge
// through that gap, though not along the middle of its view (the rays from 5 to the edge
// cross y = -1/2 at x in [1, 3]), so a single ray would not do.
Mesh chord_mesh() {
  Mesh m;
  m.vertices = {{0, 0}, {4, 0}, {2, 3}, {-10, -0.5}, {14, -0.5}, {2, -1}, {2.8, -0.5}, {3.2, -0.5}};
  m.triangles = {{0, 1, 2}, {3, 6, 0}, {6, 7, 0}, {7, 1, 0}, {7, 4, 1},
                 {3, 0, 2}, {1, 4, 2}, {3, 5, 6}, {6, 5, 7}, {7, 5, 4}};
  return m;
}

}  // namespace

TEST_CASE("constrained_delaunay_global: visible and hidden vertices", "[properties][cdt-global]") {
  SECTION("the kite: the apex across an edge is flagged unless that edge is a constraint") {
    std::vector<Point> kite = {{0, 0}, {2, -1}, {4, 0}, {2, 1}};
    Mesh flipped = mesh_of(kite, {{0, 1, 2}, {0, 2, 3}});
    auto free = properties::constrained_delaunay_global(Input{kite, {}, {}}, flipped);
    INFO(dump(free));
    CHECK(flags(free, "constrained-delaunay",
                "vertex 3 is strictly inside the circumcircle of triangle 0 (0, 1, 2) and visible "
                "from its interior",
                {0}, {3}));
    CHECK(names(free, 1, 1));
    CHECK(properties::constrained_delaunay_global(Input{kite, {{2, 0}}, {}}, flipped).empty());
  }
  SECTION("a constraint away from the triangle hides a vertex; a gap in it does not") {
    Mesh m = chord_mesh();
    REQUIRE(oracle::incircle(m.vertices[0], m.vertices[1], m.vertices[2], m.vertices[5]) > 0);
    const Input whole{m.vertices, {{3, 4}}, {}};
    REQUIRE(properties::check(whole, m, Expect{Expectation::cdt, 0, 0}).checked.size() == 6);
    auto hidden = properties::constrained_delaunay_global(whole, m);
    INFO(dump(hidden));
    CHECK_FALSE(names(hidden, 0, 5));
    // The pieces 3–6 and 7–4 are segments, the gap 6–7 is not: 5 is seen through it.
    const Input gap{m.vertices, {{3, 6}, {7, 4}}, {}};
    auto seen = properties::constrained_delaunay_global(gap, m);
    INFO(dump(seen));
    CHECK(names(seen, 0, 5));
    // With the gap closed by the segment 6–7 it is hidden again.
    const Input closed{m.vertices, {{3, 6}, {6, 7}, {7, 4}}, {}};
    CHECK_FALSE(names(properties::constrained_delaunay_global(closed, m), 0, 5));
    // Without any segment, 5 is seen.
    CHECK(names(properties::constrained_delaunay_global(Input{m.vertices, {}, {}}, m), 0, 5));
  }
  SECTION("an overlapping mesh is not witnessed") {
    auto in = points_input(unit_square());
    auto v = properties::constrained_delaunay_global(
        in, mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}}));
    CHECK(flags(v, "constrained-delaunay", "needs a valid mesh"));
  }
}

TEST_CASE("constrained_delaunay_global agrees with the local test", "[properties][cdt-global]") {
  std::mt19937_64 rng(41);
  int flagged = 0, constrained_flagged = 0;
  for (int trial = 0; trial < 120; ++trial) {
    std::uniform_int_distribution<int> coord(0, 6 + trial % 20), count(4, 24);
    std::vector<Point> p(count(rng));
    for (auto& q : p) q = {double(coord(rng)), double(coord(rng)) + 0.5 * (trial % 3)};
    std::vector<Triangle> tris = sweep_triangulation(p);
    if (tris.empty()) continue;
    // Constraints: a random subset of this triangulation's edges, so they never cross.
    std::vector<Segment> fixed;
    for (const Triangle& t : tris)
      for (int k = 0; k < 3; ++k)
        if (rng() % 4 == 0) fixed.push_back({t[k], t[(k + 1) % 3]});
    Input in{p, fixed, {}};
    Expect hull{Expectation::cdt, 0, 0};
    hull.keep_convex_hull = true;
    Mesh scrambled = mesh_of(p, tris);
    auto r = properties::check(in, scrambled, hull);
    auto global = properties::constrained_delaunay_global(in, scrambled);
    bool local_bad = false;
    for (const auto& v : r.violations)
      local_bad = local_bad || v.reason.find("is not locally Delaunay") != std::string::npos;
    INFO("trial " << trial << "\n" << dump(r) << dump(global));
    CHECK(of(r, "valid").empty());
    CHECK(local_bad == !global.empty());
    flagged += local_bad;
    // The check runs the same witness on a mesh this small.
    bool check_global = false;
    for (const auto& v : r.violations)
      check_global = check_global || v.reason.find("global witness") != std::string::npos;
    CHECK(check_global == !global.empty());
    // Legalised with the constraints fixed: a constrained Delaunay triangulation.
    make_constrained_delaunay(p, tris, fixed);
    Mesh cdt = mesh_of(p, tris);
    auto good = properties::check(in, cdt, hull);
    INFO(dump(good));
    CHECK(good.ok());
    auto good_global = properties::constrained_delaunay_global(in, cdt);
    CHECK(good_global.empty());
    // And the same mesh as a plain Delaunay triangulation fails exactly when some constraint
    // edge is not locally Delaunay: then the global witness sees through it.
    auto plain = properties::constrained_delaunay_global(Input{p, {}, {}}, cdt);
    bool dt = check_as(points_input(p), cdt, Expectation::dt).ok();
    CHECK(dt == plain.empty());
    constrained_flagged += !dt;
  }
  // The random inputs exercise both verdicts.
  CHECK(flagged > 20);
  CHECK(constrained_flagged > 20);
}
