// constraints traced in pieces: where carving (or a hole) removes part of a segment, the kept
// pieces between Steiner points are chains, the gaps between them meet no triangle's interior,
// and domain, constrained-delaunay and its global witness see the pieces as segments. A piece
// crossed by an edge is flagged; a piece whose triangle is gone is a gap that domain reports.
#include <catch2/catch.hpp>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

// The crossing of [a, b] and [c, d], computed in long double and rounded: a Steiner point a
// triangulator would make (exactly on neither segment in general).
Point crossing(const Point& a, const Point& b, const Point& c, const Point& d) {
  using L = long double;
  const L ex = L(d.x) - c.x, ey = L(d.y) - c.y;
  const L t = ((L(c.x) - a.x) * ey - (L(c.y) - a.y) * ex) /
              ((L(b.x) - a.x) * ey - (L(b.y) - a.y) * ex);
  return {double(a.x + t * (L(b.x) - a.x)), double(a.y + t * (L(b.y) - a.y))};
}

// A '#': two long segments across (0, 1) and two along (2, 3), crossing in four Steiner points
// 9 (bottom left), 10 (bottom right), 11 (top right), 12 (top left) that enclose one cell.
// Carving keeps only the cell: every segment sticks out of it into the exterior. Input point
// 8 lies in the exterior below the bottom piece 9–10 and is used by no triangle.
Input hash_input() {
  return Input{{{0, 1}, {9, 4}, {0, 6}, {9, 5}, {2, 0}, {3, 9}, {7, 0}, {6, 9}, {4.5, 2}},
               {{0, 1}, {2, 3}, {4, 5}, {6, 7}},
               {}};
}

Mesh hash_vertices() {
  const Input in = hash_input();
  const auto& p = in.points;
  Mesh m{p, {}, {}};
  m.vertices.push_back(crossing(p[0], p[1], p[4], p[5]));
  m.vertices.push_back(crossing(p[0], p[1], p[6], p[7]));
  m.vertices.push_back(crossing(p[2], p[3], p[6], p[7]));
  m.vertices.push_back(crossing(p[2], p[3], p[4], p[5]));
  return m;
}

// The cell in two triangles, split by its Delaunay diagonal.
Mesh hash_mesh() {
  Mesh m = hash_vertices();
  const auto& v = m.vertices;
  if (oracle::incircle(v[9], v[10], v[11], v[12]) > 0)
    m.triangles = {{9, 10, 12}, {10, 11, 12}};
  else
    m.triangles = {{9, 10, 11}, {9, 11, 12}};
  return m;
}

}  // namespace

TEST_CASE("the fixture's cell corners are rounded crossings, off their segments",
          "[properties][piecewise]") {
  const Input in = hash_input();
  const Mesh m = hash_vertices();
  // (corner, segment through it) for all eight: at least half are bent off, so the exact walk
  // alone cannot trace the pieces.
  const std::pair<uint32_t, uint32_t> on[] = {{9, 0}, {9, 2}, {10, 0}, {10, 3},
                                              {11, 1}, {11, 3}, {12, 1}, {12, 2}};
  int off = 0;
  for (auto [v, s] : on) {
    const auto [i, j] = in.segments[s];
    off += oracle::orient2d(in.points[i], in.points[j], m.vertices[v]) != 0;
  }
  CHECK(off >= 4);
}

TEST_CASE("cdt accepts a carved cell whose sides are pieces of crossing segments",
          "[properties][piecewise]") {
  const Input in = hash_input();
  auto r = check_as(in, hash_mesh(), Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  CHECK(ran(r, "domain"));
  CHECK(ran(r, "constraints"));
  bool noted = false;
  for (const auto& n : r.notes)
    noted = noted || n.find("constraints: 4 segments present only in pieces") == 0;
  CHECK(noted);
  // The pieces are obstacles of the global witness: it passes on its own too.
  CHECK(properties::constrained_delaunay_global(in, hash_mesh()).empty());
  // Not carved, the domain is the whole hull, which the cell does not cover.
  auto hull = check_hull_domain(in, hash_mesh(), Expectation::cdt);
  CHECK(of(hull, "domain").size() >= 1);
}

TEST_CASE("cdt flags a carved cell with a piece crossed or without its triangle",
          "[properties][piecewise]") {
  const Input in = hash_input();
  SECTION("the bottom piece 9–10 crossed: the cell fanned from input point 8 below it") {
    Mesh m = hash_vertices();
    m.triangles = {{8, 10, 11}, {8, 11, 12}, {8, 12, 9}};
    auto r = check_as(in, m, Expectation::cdt);
    INFO(dump(r));
    REQUIRE(of(r, "valid").empty());
    // Named at the first piece's end 9, where the gap to 10 enters triangle (8, 12, 9).
    CHECK(flags(r, "constraints", "segment 0 (0, 1) is missing: edge (8, 12) crosses it", {2},
                {0, 1, 8, 12}));
    CHECK(of(r, "constraints").size() == 1);
    CHECK(flags(r, "domain", "is neither on the convex hull nor on an input segment"));
  }
  SECTION("one triangle of the cell removed: its pieces are gaps, its diagonal a bare boundary") {
    Mesh m = hash_mesh();
    m.triangles.pop_back();
    auto r = check_as(in, m, Expectation::cdt);
    INFO(dump(r));
    CHECK(of(r, "constraints").empty());
    CHECK(flags(r, "domain", "is neither on the convex hull nor on an input segment", {0}));
  }
  SECTION("a corner moved 2^-20 off the crossing") {
    Mesh m = hash_mesh();
    m.vertices[10].y += 0x1p-20;
    auto r = check_as(in, m, Expectation::cdt);
    INFO(dump(r));
    CHECK(flags(r, "vertices", "extra vertex 10 is not at a crossing", {}, {10}));
    CHECK(flags(r, "constraints", "is missing"));
  }
}

TEST_CASE("a segment partly in the carved exterior without crossings: its kept part is a chain",
          "[properties][piecewise]") {
  // A 4 × 1 box of segments; segment 4 runs from e = (-1, 0.5), outside, through f on the left
  // side to g on the right side. f–g is forced: p and q beside it make it not locally Delaunay,
  // so only its being on segment 4 exempts it.
  Input in{{{0, 0}, {4, 0}, {4, 1}, {0, 1}, {0, 0.5}, {4, 0.5}, {-1, 0.5}, {2, 0.4}, {2, 0.6}},
           {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {6, 5}},
           {}};
  Mesh m = mesh_of(in.points, {{4, 0, 7}, {0, 1, 7}, {1, 5, 7}, {5, 4, 7}, {4, 5, 8}, {5, 2, 8},
                               {2, 3, 8}, {3, 4, 8}});
  auto r = check_as(in, m, Expectation::cdt);
  INFO(dump(r));
  CHECK(r.ok());
  // Without segment 4 the edge f–g is an ordinary one, and not locally Delaunay.
  Input no_cut = in;
  no_cut.segments.pop_back();
  auto r2 = check_as(no_cut, m, Expectation::cdt);
  CHECK(flags(r2, "constrained-delaunay", "edge (4, 5) is not locally Delaunay"));
}

namespace {

// A crossing taken at the other segment's end, just past this segment's end: segment 0 runs
// from a = (0, 0) to b = (4, 0); segment 1 from c = (2, 0.5) to u, which lies 2^-44 below the
// line and 2^-44 past b. They cross 3·2^-44 before b, within T of u, and a triangulator that takes
// that crossing at u bends segment 0 to a → u → b. Carving keeps the cell (a, u, c) (segment 2
// closes it) and eats b. The straight gap [a, b] enters the cell, so the chain must pass u,
// whose projection is past b's, and end with the gap [u, b] of length 2^-43.5 outside the cell.
Input overshoot_input(bool reversed) {
  constexpr double e = 0x1p-44;
  Input in{{{0, 0}, {4, 0}, {2, 0.5}, {4 + e, -e}}, {{0, 1}, {2, 3}, {2, 0}}, {}};
  if (reversed) in.segments[0] = {1, 0};  // u then lies before b's projection: at the start
  return in;
}

}  // namespace

TEST_CASE("a chain may overshoot its segment's end by the tolerance, at either end",
          "[properties][piecewise]") {
  for (bool reversed : {false, true}) {
    INFO("segment 0 " << (reversed ? "from b to a" : "from a to b"));
    const Input in = overshoot_input(reversed);
    // The premise: u is past b along a → b, and [a, b] meets the cell's interior.
    CHECK(oracle::dot_sign(in.points[3], in.points[1], in.points[0], in.points[1]) < 0);
    CHECK(oracle::orient2d(in.points[0], in.points[3], in.points[1]) > 0);
    {
      INFO("the cell alone: accepted, segment 0 in one piece and a gap");
      const Mesh m = mesh_of(in.points, {{0, 3, 2}});
      auto r = check_as(in, m, Expectation::cdt);
      INFO(dump(r));
      CHECK(r.ok());
      bool noted = false;
      for (const auto& n : r.notes)
        noted = noted || n.find("constraints: 1 segments present only in pieces") == 0;
      CHECK(noted);
    }
    {
      INFO("the cell cut below the segment by input point e: the piece a–u is missing");
      // e = (3, -0.5) below; the triangles (a, e, c), (e, u, c) put edge (e, c) across
      // segment 0, and the gap [a, u] across both triangles.
      Input cut = in;
      cut.points.push_back({3, -0.5});
      const Mesh m = mesh_of(cut.points, {{0, 4, 2}, {4, 3, 2}});
      auto r = check_as(cut, m, Expectation::cdt);
      INFO(dump(r));
      CHECK(of(r, "valid").empty());
      CHECK(flags(r, "constraints", "is missing"));
      CHECK(of(r, "constraints").size() == 1);
    }
  }
}
