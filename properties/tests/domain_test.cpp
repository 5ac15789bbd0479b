// domain: triangles left in a hole, holes without seeds (gaps), pockets cut from the hull, and
// triangles outside the hull.
#include <catch2/catch.hpp>

#include "oracle/exact.h"
#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

// A 6 × 6 square with a 2 × 2 square hole in the middle, bounded by segments.
Input framed_hole() {
  return Input{{{0, 0}, {6, 0}, {6, 6}, {0, 6}, {2, 2}, {4, 2}, {4, 4}, {2, 4}},
               {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}},
               {{3, 2.5}}};  // below both diagonals of the inner square: in its lower triangle
}

bool inner(const Triangle& t) { return t[0] >= 4 && t[1] >= 4 && t[2] >= 4; }

}  // namespace

TEST_CASE("domain flags a triangle left in a hole", "[properties][domain]") {
  Input in = framed_hole();
  auto all = delaunay_of(in.points);
  std::vector<Triangle> ring;
  for (const auto& t : all)
    if (!inner(t)) ring.push_back(t);
  CHECK(check_as(in, mesh_of(in.points, ring), Expectation::cdt).ok());
  // Keep the hole triangle that holds the seed.
  std::vector<Triangle> leaky = ring;
  auto holds_seed = [&](const Triangle& t) {
    const auto& p = in.points;
    for (int k = 0; k < 3; ++k)
      if (oracle::orient2d(p[t[k]], p[t[(k + 1) % 3]], in.holes[0]) <= 0) return false;
    return inner(t);
  };
  auto seeded = std::find_if(all.begin(), all.end(), holds_seed);
  REQUIRE(seeded != all.end());
  leaky.push_back(*seeded);
  const uint32_t t = leaky.size() - 1;
  auto r = check_as(in, mesh_of(in.points, leaky), Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "domain", "hole seed 0 lies in triangle", {t}));
  CHECK(flags(r, "domain", "1 triangles reachable from it"));
  // Keep both: the flood reaches both hole triangles and stops at the segments.
  auto r2 = check_as(in, mesh_of(in.points, all), Expectation::cdt);
  INFO(dump(r2));
  CHECK(flags(r2, "domain", "2 triangles reachable from it"));
  // For dt, holes and segments do not count.
  CHECK(check_as(in, mesh_of(in.points, all), Expectation::dt).ok());
}

TEST_CASE("domain flags a gap: a hole without a seed", "[properties][domain]") {
  Input in = framed_hole();
  auto tris = delaunay_of(in.points);
  std::erase_if(tris, inner);
  SECTION("the seed is missing") {
    in.holes.clear();
    auto r = check_as(in, mesh_of(in.points, tris), Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "domain", "holds no hole seed", {}, {4, 5, 6, 7}));
  }
}

TEST_CASE("domain flags a gap: a missing interior triangle", "[properties][domain]") {
  Input in{{{0, 0}, {10, 0}, {5, 10}, {4, 3}, {6, 3}, {5, 4.5}}, {}, {}};
  auto tris = delaunay_of(in.points);
  REQUIRE(check_as(in, mesh_of(in.points, tris), Expectation::cdt).ok());
  std::erase_if(tris, [](const Triangle& t) { return t[0] > 2 && t[1] > 2 && t[2] > 2; });
  auto r = check_as(in, mesh_of(in.points, tris), Expectation::cdt);
  INFO(dump(r));
  CHECK(of(r, "valid").empty());  // a hole is a legal shape for a PSLG mesh
  CHECK(flags(r, "domain", "is neither on the convex hull nor on an input segment"));
  CHECK(flags(r, "domain", "holds no hole seed", {}, {3, 4, 5}));
}

TEST_CASE("domain: a hole that reaches the hull leaves a pocket", "[properties][domain]") {
  // The notch [1, 3] × [0, 1] cut from the bottom of a 4 × 4 square.
  Input in{{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 0}, {3, 0}, {3, 1}, {1, 1}},
           {{4, 7}, {7, 6}, {6, 5}},
           {{2, 0.5}}};
  auto all = delaunay_of(in.points);
  auto notch = [](const Triangle& t) { return t[0] >= 4 && t[1] >= 4 && t[2] >= 4; };
  std::vector<Triangle> kept;
  for (const auto& t : all)
    if (!notch(t)) kept.push_back(t);
  REQUIRE(kept.size() + 2 == all.size());
  SECTION("keeping the convex hull, the pocket needs its seed") {
    auto r = check_hull_domain(in, mesh_of(in.points, kept), Expectation::cdt);
    INFO(dump(r));
    CHECK(r.ok());
    in.holes.clear();
    auto r2 = check_hull_domain(in, mesh_of(in.points, kept), Expectation::cdt);
    INFO(dump(r2));
    CHECK(flags(r2, "domain", "the pocket between the hull and the boundary from vertex 4 to 5"));
    in.holes = {{2, 0.5}};
    auto r3 = check_hull_domain(in, mesh_of(in.points, all), Expectation::cdt);
    INFO(dump(r3));
    CHECK(flags(r3, "domain", "hole seed 0 lies in triangle"));
  }
  SECTION("carving, the outside reaches the notch through the bottom edge") {
    in.holes.clear();
    auto r = check_as(in, mesh_of(in.points, kept), Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "domain", "hull edge (0, 4) is not on a segment"));  // and the rest of the hull
  }
  SECTION("carving, with the whole boundary made of segments: an enclosed notch needs a seed") {
    in.holes.clear();
    in.segments.insert(in.segments.end(), {{0, 4}, {4, 5}, {5, 1}, {1, 2}, {2, 3}, {3, 0}});
    auto r = check_as(in, mesh_of(in.points, kept), Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "domain", "holds no hole seed"));
  }
}

TEST_CASE("domain: by default the exterior of a concave domain is carved away",
          "[properties][domain]") {
  // A square with a V cut into its top: segments follow the polygon, the hull is the square.
  Input in{{{0, 0}, {4, 0}, {4, 4}, {2, 2}, {0, 4}}, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}}, {}};
  auto all = delaunay_of(in.points);
  auto in_v = [](const Triangle& t) {
    auto s = t;
    std::sort(s.begin(), s.end());
    return s == Triangle{2, 3, 4};
  };
  std::vector<Triangle> polygon;
  for (const auto& t : all)
    if (!in_v(t)) polygon.push_back(t);
  REQUIRE(polygon.size() + 1 == all.size());
  auto r = check_as(in, mesh_of(in.points, polygon), Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  // Keeping the V's triangle: it is reachable from the outside through hull edge (2, 4).
  const uint32_t v = std::find_if(all.begin(), all.end(), in_v) - all.begin();
  auto r2 = check_as(in, mesh_of(in.points, all), Expectation::cdt);
  INFO(dump(r2));
  CHECK(flags(r2, "domain", "hull edge (2, 4) is not on a segment", {v}));
  CHECK(flags(r2, "domain", "1 triangles reachable from it"));
  // With keep_convex_hull the polygon alone leaves an unseeded pocket, the full hull passes.
  CHECK(flags(check_hull_domain(in, mesh_of(in.points, polygon), Expectation::cdt), "domain",
              "holds no hole seed"));
  CHECK(check_hull_domain(in, mesh_of(in.points, all), Expectation::cdt).ok());
}

TEST_CASE("domain flags a triangle outside the hull", "[properties][domain]") {
  Input in{unit_square(), {}, {}};
  Mesh m = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}, {0, 4, 1}});
  m.vertices.push_back({0.5, -0.5});
  auto r = check_as(in, m, Expectation::conforming);
  INFO(dump(r));
  CHECK(of(r, "valid").empty());
  CHECK(flags(r, "domain", "boundary edge (0, 4) is neither on the convex hull", {2}, {0, 4}));
}

TEST_CASE("domain: input points inside holes need not be vertices", "[properties][domain]") {
  Input in = framed_hole();
  in.points.push_back({3.5, 2.5});  // inside the hole
  auto tris = delaunay_of(std::vector<Point>(in.points.begin(), in.points.begin() + 8));
  std::erase_if(tris, inner);
  auto r = check_as(in, mesh_of(in.points, tris), Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  // For dt the same point is simply missing.
  CHECK(flags(check_as(in, mesh_of(in.points, tris), Expectation::dt), "vertices",
              "input point 8 is not a vertex"));
}

TEST_CASE("domain flags a mesh without triangles that nothing explains", "[properties][domain]") {
  using namespace circumspect;
  const std::vector<Point> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Mesh empty{square, {}, {}};
  properties::Expect cdt;
  cdt.kind = properties::Expectation::cdt;
  auto domain_flags = [&](const Input& in, const properties::Expect& e) {
    for (const auto& v : properties::check(in, empty, e).violations)
      if (v.property == "domain") return true;
    return false;
  };
  // No segments, no seed: the hull is the domain and must be covered.
  CHECK(domain_flags(Input{square, {}, {}}, cdt));
  // A seed outside the hull removes nothing.
  CHECK(domain_flags(Input{square, {}, {{5, 5}}}, cdt));
  // A seed inside the hull, with no segment to stop it, removes everything: empty is right.
  CHECK_FALSE(domain_flags(Input{square, {}, {{0.5, 0.5}}}, cdt));
  // Carving with a hull edge off the segments: the outside reaches everything.
  CHECK_FALSE(domain_flags(Input{square, {{0, 2}}, {}}, cdt));
  // Carving, but the whole boundary is segments: the square is the domain.
  CHECK(domain_flags(Input{square, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}, {}}, cdt));
}

TEST_CASE("domain: a seed outside the hull seeds nothing, even where a rounded split point "
          "makes the mesh cover it",
          "[properties][domain]") {
  // Hull edge A → B of the triangle A B C is split at S, 10^-13 outside it (within the stated
  // tolerance, as a refiner's rounded split point may lie); the mesh A S C, S B C bulges over
  // the edge by that much. (The hole-refilled finding of fuzz_refine: the seed of the input
  // lay an ulp outside its hull, and a split of that hull edge covered it.)
  const Point A{0, 0}, B{3, 1}, C{0, 3}, S{1, 1.0 / 3 - 1e-13};
  REQUIRE(oracle::orient2d(A, B, S) < 0);
  const std::vector<Triangle> tris{{0, 3, 2}, {3, 1, 2}};
  Mesh m = mesh_of({A, B, C, S}, tris);
  const Point outside{1.5, 0.5 - 1e-14};  // below the line A B, above S B: in triangle S B C
  REQUIRE(oracle::orient2d(A, B, outside) < 0);
  REQUIRE(oracle::orient2d(S, B, outside) > 0);
  Input in{{A, B, C}, {{2, 0}}, {outside}};
  for (auto kind : {Expectation::cdt, Expectation::quality}) {
    auto r = check_hull_domain(in, m, kind);
    INFO(dump(r));
    CHECK(!flags(r, "domain", "hole seed"));
  }
  // Just inside the hull, the same triangle holds the seed: flagged.
  in.holes = {{1.5, 0.5 + 1e-14}};
  REQUIRE(oracle::orient2d(A, B, in.holes[0]) > 0);
  auto r = check_hull_domain(in, m, Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "domain", "hole seed 0 lies in triangle", {1}));
}

TEST_CASE("domain: a seed within the tolerance of a segment seeds neither side of it",
          "[properties][domain]") {
  // The triangle A B C, carved by its three segments, inside the hull A D B C. Segment A B is
  // split at S, 10^-13 beyond it toward D (within the stated tolerance), so the mesh A S C,
  // S B C covers a sliver of the carved exterior. (The fuzz_refine finding cbbba487: a seed
  // ulps outside a segment, covered once the segment's split point was rounded toward it.)
  const Point A{0, 0}, B{3, 1}, C{0, 3}, D{3, -2}, S{1, 1.0 / 3 - 1e-13};
  REQUIRE(oracle::orient2d(A, B, S) < 0);
  const std::vector<Triangle> tris{{0, 4, 2}, {4, 1, 2}};
  Mesh m = mesh_of({A, B, C, D, S}, tris);
  const Point beyond{1.5, 0.5 - 1e-14};  // outside A B, inside triangle S B C
  REQUIRE(oracle::orient2d(A, B, beyond) < 0);
  REQUIRE(oracle::orient2d(S, B, beyond) > 0);
  Input in{{A, B, C, D}, {{0, 1}, {1, 2}, {2, 0}}, {beyond}};
  for (auto kind : {Expectation::cdt, Expectation::quality}) {
    auto r = check_as(in, m, kind);
    INFO(dump(r));
    CHECK(!flags(r, "domain", "hole seed"));
  }
  // A seed farther from the segment than the tolerance, in the same triangle, is flagged.
  in.holes = {{1.5, 0.52}};
  auto r = check_as(in, m, Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "domain", "hole seed 0 lies in triangle", {1}));
}

TEST_CASE("domain: a seed within the tolerance of a hole's boundary seeds that hole",
          "[properties][domain]") {
  // The seed of the inner square [2, 4]² lies 10^-15 below its bottom edge, in the covered ring:
  // at the rounding scale it seeds the hole (and floods nothing). (The fuzz_refine finding
  // 8aa6cc10: a seed ulps from a segment, on the kept side of the rounded split points, so the
  // eaten region on the other side seemed to hold no seed.)
  Input in = framed_hole();
  auto tris = delaunay_of(in.points);
  std::erase_if(tris, inner);
  in.holes = {{3, 2 - 1e-15}};
  REQUIRE(oracle::orient2d(in.points[4], in.points[5], in.holes[0]) < 0);
  auto r = check_as(in, mesh_of(in.points, tris), Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  // Farther than the tolerance: the hole holds no seed, and the seed floods the ring.
  in.holes = {{3, 1.9}};
  auto r2 = check_as(in, mesh_of(in.points, tris), Expectation::cdt);
  INFO(dump(r2));
  CHECK(flags(r2, "domain", "holds no hole seed"));
  CHECK(flags(r2, "domain", "hole seed 0 lies in triangle"));
}

TEST_CASE("domain: the region between the hull and a covered island needs a seed",
          "[properties][domain]") {
  // Keeping the hull [0, 6]², only the island [2, 4]² (bounded by segments) is covered: the
  // region around it is uncovered and must be seeded. A seed exactly on the island's boundary
  // seeds it (the fuzz_refine finding c48d938a: the seed was an input vertex where the covered
  // region touched the hull).
  Input in = framed_hole();
  in.segments = {{4, 5}, {5, 6}, {6, 7}, {7, 4}};
  std::vector<Triangle> island;
  for (const auto& t : delaunay_of(in.points))
    if (inner(t)) island.push_back(t);
  REQUIRE(island.size() == 2);
  in.holes.clear();
  auto r = check_hull_domain(in, mesh_of(in.points, island), Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "domain", "gap: the region between the hull and the boundary cycle"));
  for (Point seed : {Point{1, 1}, Point{2, 2}, Point{3, 2}}) {
    in.holes = {seed};
    auto r2 = check_hull_domain(in, mesh_of(in.points, island), Expectation::cdt);
    INFO("seed " << seed.x << " " << seed.y << "\n" << dump(r2));
    CHECK(!flags(r2, "domain", "gap"));
  }
}
