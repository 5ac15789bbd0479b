// cdt with Steiner points at crossings: the rounded intersection is accepted within the stated
// tolerance (oracle/exact_extra.h) by vertices, constraints and domain, and a note says so;
// a point 2^-20 away, a point on one segment only, a missing piece, a triangle left in a hole
// and a non-Delaunay unconstrained edge beside the crossing are flagged.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <iostream>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

// Segments 0 (0,0)–(7,3) and 1 (0,3)–(5,0) cross at (35/12, 5/4), which is no double: its
// rounding s is exactly on neither segment. The hull edges are segments too, so the default
// carving keeps the quadrilateral.
Input crossing_input() {
  return Input{{{0, 0}, {7, 3}, {0, 3}, {5, 0}},
               {{0, 1}, {2, 3}, {0, 3}, {3, 1}, {1, 2}, {2, 0}},
               {}};
}

const Point kSteiner{35.0 / 12, 1.25};  // the crossing rounded to nearest

// The four triangles around Steiner vertex 4, and the constrained subsegments.
Mesh crossing_mesh(Point steiner = kSteiner) {
  Mesh m = mesh_of(crossing_input().points, {{0, 3, 4}, {3, 1, 4}, {1, 2, 4}, {2, 0, 4}});
  m.vertices.push_back(steiner);
  m.segments = {{0, 4}, {4, 1}, {2, 4}, {4, 3}, {0, 3}, {3, 1}, {1, 2}, {2, 0}};
  return m;
}

bool noted(const Report& r, std::string_view text) {
  for (const auto& n : r.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("the fixture's Steiner point is the rounded crossing, exactly on neither segment",
          "[properties][crossings]") {
  const Input in = crossing_input();
  CHECK(oracle::orient2d(in.points[0], in.points[1], kSteiner) != 0);
  CHECK(oracle::orient2d(in.points[2], in.points[3], kSteiner) != 0);
  CHECK(oracle::within_tolerance(in.points[0], in.points[1], kSteiner));
  CHECK(oracle::within_tolerance(in.points[2], in.points[3], kSteiner));
}

TEST_CASE("cdt accepts a Steiner point at a crossing and notes the tolerance",
          "[properties][crossings]") {
  const Input in = crossing_input();
  auto r = check_as(in, crossing_mesh(), Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  CHECK(noted(r, "constraints: 1 Steiner points accepted within tolerance of their segments "
                 "(segments 0, 1; T = 2^-40·M + 2^-1060"));
  CHECK(noted(r, "vertices: 1 Steiner points accepted at crossings"));
  CHECK(noted(r, std::string(oracle::kToleranceText)));
  CHECK(noted(r, "global witness"));
  // The same in 1-based numbering: the segments are named as the .poly numbers them.
  Expect one{Expectation::cdt, 0, 0};
  one.index_base = 1;
  CHECK(noted(properties::check(in, crossing_mesh(), one), "(segments 1, 2;"));
}

TEST_CASE("cdt flags a Steiner point 2^-20 away from the crossing", "[properties][crossings]") {
  const Input in = crossing_input();
  auto r = check_as(in, crossing_mesh({kSteiner.x, kSteiner.y + std::ldexp(1.0, -20)}),
                    Expectation::cdt);
  INFO(dump(r));
  CHECK(flags(r, "vertices",
              "extra vertex 4 is not at a crossing of input segments (within T of fewer than two",
              {}, {4}));
  CHECK(flags(r, "vertices", std::string(oracle::kToleranceText)));
  CHECK(flags(r, "constraints", "segment 0 (0, 1) is missing", {}, {0, 1}));
  CHECK(flags(r, "constraints", "segment 1 (2, 3) is missing", {}, {2, 3}));
  CHECK(flags(r, "constraints", "mesh segment 0 (0, 4) does not lie on any input segment"));
  CHECK_FALSE(noted(r, "accepted within tolerance"));
}

TEST_CASE("cdt flags a Steiner point on one segment only", "[properties][crossings]") {
  SECTION("a point on one segment of a square") {
    Input in{unit_square(), {{0, 2}}, {}};
    Mesh m = mesh_of(in.points, {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}});
    m.vertices.push_back({0.5, 0.5});
    auto r = check_hull_domain(in, m, Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "vertices", "extra vertex 4 is not at a crossing of input segments", {}, {4}));
    CHECK(of(r, "vertices").size() == 1);
  }
  SECTION("a second Steiner point on segment 0, beside the crossing") {
    const Input in = crossing_input();
    Mesh m = crossing_mesh();
    m.vertices.push_back({3.5, 1.5});  // exactly on (0,0)–(7,3), between s and (7,3)
    m.triangles = {{0, 3, 4}, {3, 5, 4}, {3, 1, 5}, {1, 2, 5}, {2, 4, 5}, {2, 0, 4}};
    m.segments.clear();
    auto r = check_as(in, m, Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "vertices", "extra vertex 5 is not at a crossing", {}, {5}));
    CHECK_FALSE(flags(r, "vertices", "extra vertex 4"));
    CHECK(of(r, "constraints").empty());  // the chain 0 → 4 → 5 → 1 is there
  }
  SECTION("a point within tolerance of two segments on one line is no crossing") {
    Input in{{{0, 0}, {4, 0}, {2, 2}, {1, 0}, {3, 0}}, {{0, 4}, {3, 1}}, {}};
    Mesh m = mesh_of(in.points, {{0, 3, 2}, {3, 5, 2}, {5, 4, 2}, {4, 1, 2}});
    m.vertices.push_back({2, 0});
    auto r = check_hull_domain(in, m, Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "vertices", "extra vertex 5 is not at a crossing", {}, {5}));
  }
}

TEST_CASE("constraints: a chain through a Steiner point, and a missing piece",
          "[properties][crossings]") {
  const Input in = crossing_input();
  SECTION("the chain passes; conforming accepts it too") {
    auto r = check_as(in, crossing_mesh(), Expectation::conforming);
    INFO(dump(r));
    CHECK(of(r, "constraints").empty());
    CHECK(noted(r, "constraints: 1 Steiner points accepted"));
  }
  SECTION("the piece s–(7,3) replaced by a detour through a point off it: segment 0 is missing") {
    Mesh m = crossing_mesh();
    m.vertices.push_back({3.5, 1.6});  // 0.1 above (0,0)–(7,3)
    m.triangles = {{0, 3, 4}, {3, 5, 4}, {3, 1, 5}, {1, 2, 5}, {2, 4, 5}, {2, 0, 4}};
    m.segments.clear();
    auto r = check_as(in, m, Expectation::cdt);
    INFO(dump(r));
    // Named from the Steiner point, as far as the chain got: the segment leaves it through the
    // edge (3, 5) of triangle 1.
    CHECK(flags(r, "constraints", "segment 0 (0, 1) is missing: edge (3, 5) crosses it", {1},
                {0, 1, 3, 5}));
    CHECK(of(r, "constraints").size() == 1);
    CHECK(flags(r, "vertices", "extra vertex 5 is not at a crossing", {}, {5}));
  }
  SECTION("an input vertex off the segment without a Steiner point is no chain") {
    // Segment (0,0)–(4,0); the mesh reaches (4,0) only through (2, 2^-45), within T of it.
    const double e = std::ldexp(1.0, -45);
    Input flat{{{0, 0}, {4, 0}, {2, e}, {2, -1}, {2, 1}}, {{0, 1}}, {}};
    Mesh m = mesh_of(flat.points, {{0, 3, 2}, {3, 1, 2}, {0, 2, 4}, {2, 1, 4}});
    auto r = check_hull_domain(flat, m, Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "constraints",
                "segment 0 (0, 1) is missing: the only chain near it leaves it through input "
                "vertices alone"));
  }
}

TEST_CASE("domain follows the chains through a Steiner point", "[properties][crossings]") {
  // A hole seed in the bottom triangle (0, (5,0), s), a pocket between hull segment 0–3 and
  // the pieces 0–s and s–3, which are within tolerance only.
  Input in = crossing_input();
  in.holes = {{2.5, 0.5}};
  Mesh m = crossing_mesh();
  m.triangles.erase(m.triangles.begin());
  std::erase(m.segments, Segment{0, 3});  // no longer an edge: the hole reaches the hull
  auto r = check_as(in, m, Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  SECTION("a triangle left in the hole is flagged") {
    auto r2 = check_as(in, crossing_mesh(), Expectation::cdt);
    INFO(dump(r2));
    CHECK(flags(r2, "domain", "hole seed 0 lies in triangle 0", {0}));
    CHECK(flags(r2, "domain", "1 triangles reachable from it"));
  }
  SECTION("with the Steiner point moved off, the hole's boundary is on no segment") {
    Mesh off = m;
    off.vertices[4].y += std::ldexp(1.0, -20);
    auto r2 = check_as(in, off, Expectation::cdt);
    INFO(dump(r2));
    CHECK(flags(r2, "domain", "is neither on the convex hull nor on an input segment"));
  }
}

TEST_CASE("constrained-delaunay beside a crossing: an unconstrained edge must be Delaunay",
          "[properties][crossings]") {
  // A fifth point (2.5, -1) below the hull edge 0–3, inside the circumcircle of (0, 3, s).
  Input in = crossing_input();
  in.points.push_back({2.5, -1});
  in.segments = {{0, 1}, {2, 3}, {0, 4}, {4, 3}, {3, 1}, {1, 2}, {2, 0}};
  Mesh good = mesh_of(in.points, {{0, 4, 5}, {4, 3, 5}, {3, 1, 5}, {1, 2, 5}, {2, 0, 5}});
  good.vertices.push_back(kSteiner);
  auto r = check_as(in, good, Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  Mesh bad = good;
  bad.triangles = {{0, 3, 5}, {0, 4, 3}, {3, 1, 5}, {1, 2, 5}, {2, 0, 5}};
  auto r2 = check_as(in, bad, Expectation::cdt);
  INFO(dump(r2));
  CHECK(flags(r2, "constrained-delaunay", "edge (0, 3) is not locally Delaunay", {0, 1}));
  CHECK(flags(r2, "constrained-delaunay",
              "vertex 4 is strictly inside the circumcircle of triangle 0 (0, 3, 5) and visible",
              {0}, {4}));
  // Made a segment, the edge 0–3 is exempt and hides 4 from (0, 3, s) — but then the input
  // differs, and hull edges 0–4 and 4–3 are still segments, so the mesh is a CDT of it.
  in.segments.push_back({0, 3});
  auto r3 = check_as(in, bad, Expectation::cdt);
  INFO(dump(r3));
  CHECK(of(r3, "constrained-delaunay").empty());
}

namespace {

// A jittered grid whose every `stride`-th cell holds two crossing segments, its diagonals,
// meeting at a Steiner point (the crossing computed in long double, rounded); the other cells
// are split by one diagonal.
std::pair<Input, Mesh> crossing_grid(uint32_t cols, uint32_t rows, uint32_t stride) {
  Mesh grid = jittered_grid(cols, rows, 0.15, 11);
  Input in{grid.vertices, {}, {}};
  Mesh m{grid.vertices, {}, {}};
  auto at = [&](uint32_t i, uint32_t j) { return j * (cols + 1) + i; };
  uint32_t cell = 0;
  for (uint32_t j = 0; j < rows; ++j)
    for (uint32_t i = 0; i < cols; ++i, ++cell) {
      uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (cell % stride != 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
        continue;
      }
      const Point &pa = m.vertices[a], &pb = m.vertices[b], &pc = m.vertices[c],
                  &pd = m.vertices[d];
      // a + t (c - a) on the line b d: t = cross(b - a, d - b) / cross(c - a, d - b).
      long double ex = pd.x - (long double)pb.x, ey = pd.y - (long double)pb.y;
      long double t = ((pb.x - (long double)pa.x) * ey - (pb.y - (long double)pa.y) * ex) /
                      ((pc.x - (long double)pa.x) * ey - (pc.y - (long double)pa.y) * ex);
      const uint32_t s = static_cast<uint32_t>(m.vertices.size());
      m.vertices.push_back({double(pa.x + t * (pc.x - (long double)pa.x)),
                            double(pa.y + t * (pc.y - (long double)pa.y))});
      m.triangles.insert(m.triangles.end(), {{a, b, s}, {b, c, s}, {c, d, s}, {d, a, s}});
      in.segments.push_back({a, c});
      in.segments.push_back({b, d});
    }
  return {in, m};
}

}  // namespace

TEST_CASE("cdt: many crossings in a grid are all accepted", "[properties][crossings]") {
  auto [in, m] = crossing_grid(30, 30, 1);
  Expect hull{Expectation::cdt, 0, 0};
  hull.keep_convex_hull = true;
  auto r = properties::check(in, m, hull);
  INFO(dump(r));
  CHECK(of(r, "vertices").empty());
  CHECK(of(r, "constraints").empty());
  CHECK(of(r, "domain").empty());
  CHECK(noted(r, "vertices: 900 Steiner points accepted"));
  // Moving one Steiner point 2^-20 is flagged, and only that one.
  m.vertices[m.vertices.size() - 7].x += std::ldexp(1.0, -20);
  auto moved = properties::check(in, m, hull);
  CHECK(of(moved, "vertices").size() == 1);
  CHECK(of(moved, "constraints").size() >= 1);
}

// Not part of the suite (hidden tag): 10^5 points with 10^4 segments and 5000 crossings.
TEST_CASE("timing: cdt check with 10^4 crossing segments", "[.perf]") {
  auto [in, m] = crossing_grid(316, 316, 20);
  Expect hull{Expectation::cdt, 0, 0};
  hull.keep_convex_hull = true;
  auto start = std::chrono::steady_clock::now();
  auto r = properties::check(in, m, hull);
  auto seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << m.vertices.size() << " vertices, " << in.segments.size() << " segments, "
            << m.vertices.size() - in.points.size() << " Steiner points: cdt check " << seconds
            << " s\n";
  CHECK(of(r, "vertices").empty());
  CHECK(of(r, "constraints").empty());
}

TEST_CASE("segments_cross: only interiors meeting in one point", "[properties][crossings]") {
  using circumspect::properties::segments_cross;
  const std::vector<circumspect::Point> p = {{0, 0}, {2, 2}, {0, 2}, {2, 0}, {1, 1}, {3, 3}, {4, 0}};
  auto with = [&](std::vector<circumspect::Segment> s) { return circumspect::Input{p, s, {}}; };
  CHECK(segments_cross(with({{0, 1}, {2, 3}})));   // an X
  CHECK_FALSE(segments_cross(with({{0, 1}, {4, 5}})));  // collinear, overlapping
  CHECK_FALSE(segments_cross(with({{0, 1}, {2, 4}})));  // touching at an end (through vertex)
  CHECK_FALSE(segments_cross(with({{0, 2}, {3, 6}})));  // apart
  CHECK_FALSE(segments_cross(with({{0, 1}, {1, 3}})));  // sharing an end
  CHECK_FALSE(segments_cross(with({})));
  // The X's crossing (1, 1) is a pair of doubles; a skewed one is not.
  CHECK_FALSE(circumspect::properties::crossing_rounded(with({{0, 1}, {2, 3}})));
  const circumspect::Input skew{{{0, 0}, {4, 0}, {4, 4}, {0, 4.1}}, {{0, 2}, {1, 3}}, {}};
  CHECK(circumspect::properties::crossing_rounded(skew));
  CHECK_FALSE(circumspect::properties::crossing_rounded(with({{0, 1}, {4, 5}})));
}

TEST_CASE("seed_on_constraint: seeds on input points or segments", "[properties][crossings]") {
  using circumspect::Input;
  using circumspect::properties::seed_on_constraint;
  const std::vector<circumspect::Point> p = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  CHECK(seed_on_constraint(Input{p, {{0, 2}}, {{2, 2}}}));      // on the diagonal segment
  CHECK(seed_on_constraint(Input{p, {{0, 2}}, {{4, 4}}}));      // on a point
  CHECK_FALSE(seed_on_constraint(Input{p, {{0, 2}}, {{1, 2}}}));  // off both
  CHECK_FALSE(seed_on_constraint(Input{p, {{0, 2}}, {{5, 5}}}));  // on the line, past the end
}

TEST_CASE("crossings_are_vertices: every crossing a mesh vertex, exactly", "[properties][crossings]") {
  // (0,0)-(2,2) and (0,2)-(2,0) cross at (1,1), a pair of doubles.
  Input in;
  in.points = {{0, 0}, {2, 2}, {0, 2}, {2, 0}};
  in.segments = {{0, 1}, {2, 3}};
  Mesh with;
  with.vertices = in.points;
  with.vertices.push_back({1, 1});
  CHECK(properties::crossings_are_vertices(in, with));
  Mesh snapped = with;
  snapped.vertices.back() = {1, std::nextafter(1.0, 2.0)};  // taken an ulp away
  CHECK_FALSE(properties::crossings_are_vertices(in, snapped));
  // No crossing (touching at an end is none): nothing to be a vertex.
  in.segments = {{0, 1}, {1, 3}};
  CHECK(properties::crossings_are_vertices(in, snapped));
  // A crossing that is no pair of doubles: no vertex can be it.
  in.points = {{0, 0}, {3, 1}, {0, 1}, {2, 0}};  // they cross at (6/5, 2/5)
  in.segments = {{0, 1}, {2, 3}};
  Mesh any;
  any.vertices = in.points;
  any.vertices.push_back({1.2, 0.4});
  CHECK_FALSE(properties::crossings_are_vertices(in, any));
}
