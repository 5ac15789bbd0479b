// Tests of `sweep`, with checks of its own: everything is derived from the triangle list and
// every sign is decided with predicates::Exact, whatever kernel the run used.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "fuzz/generators.h"
#include "impl/sweep/sweep.h"
#include "predicates/kernel.h"

using namespace circumspect;
using predicates::Exact;

namespace {

Mesh triangulate(const Input& in, Kernel k = Kernel::robust) {
  Options o;
  o.kernel = k;
  return impl::sweep(in, o);
}

Input of(std::vector<Point> p) {
  Input in;
  in.points = std::move(p);
  return in;
}

Input family(const char* name, std::size_t n, uint64_t seed = 7) {
  const fuzz::Family* f = fuzz::find_family(name);
  REQUIRE(f != nullptr);
  return f->generate(n, seed);
}

// For every point, the lowest index with the same coordinates (-0.0 == 0.0).
std::vector<uint32_t> first_copy(const std::vector<Point>& p) {
  std::vector<uint32_t> idx(p.size()), first(p.size());
  for (uint32_t i = 0; i < p.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](uint32_t a, uint32_t b) {
    if (p[a].x != p[b].x) return p[a].x < p[b].x;
    if (p[a].y != p[b].y) return p[a].y < p[b].y;
    return a < b;
  });
  for (std::size_t k = 0; k < idx.size(); ++k)
    first[idx[k]] = (k > 0 && p[idx[k]] == p[idx[k - 1]]) ? first[idx[k - 1]] : idx[k];
  return first;
}

struct Summary {
  std::string error;         // empty: every check passed
  std::size_t distinct = 0;  // distinct input points
  std::size_t boundary = 0;  // boundary edges
};

uint64_t key(uint32_t a, uint32_t b) { return uint64_t(a) << 32 | b; }

// The checks: vertices are the input; triangles name first copies only, are strictly CCW, and
// use each directed edge once; every distinct point is a vertex; the boundary is one cycle that
// turns left or goes straight at every vertex; T = 2m - b - 2; every interior edge is locally
// Delaunay. With `all_inside`, also no point lies strictly right of a boundary edge (O(n·b)).
Summary verify(const Input& in, const Mesh& mesh, bool all_inside) {
  Summary s;
  const auto& p = in.points;
  auto fail = [&](std::string why) {
    if (s.error.empty()) s.error = std::move(why);
    return s;
  };
  if (mesh.vertices.size() != p.size()) return fail("vertex count differs from the input");
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!(mesh.vertices[i] == p[i])) return fail("vertex " + std::to_string(i) + " changed");
  if (!mesh.segments.empty()) return fail("segments not empty");

  const auto first = first_copy(p);
  std::vector<uint32_t> distinct;
  for (uint32_t i = 0; i < p.size(); ++i)
    if (first[i] == i) distinct.push_back(i);
  s.distinct = distinct.size();
  bool collinear = true;
  for (std::size_t k = 2; k < distinct.size() && collinear; ++k)
    collinear = Exact::orient2d(p[distinct[0]], p[distinct[1]], p[distinct[k]]) == 0;
  if (collinear) {
    if (!mesh.triangles.empty()) return fail("triangles for collinear input or < 3 points");
    return s;
  }

  std::unordered_map<uint64_t, uint32_t> opposite;  // directed edge → third corner
  opposite.reserve(mesh.triangles.size() * 3);
  std::vector<char> used(p.size(), 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tr = mesh.triangles[t];
    for (uint32_t v : tr) {
      if (v >= p.size()) return fail("triangle " + std::to_string(t) + " indexes past the points");
      if (first[v] != v)
        return fail("triangle " + std::to_string(t) + " uses a later copy " + std::to_string(v));
      used[v] = 1;
    }
    if (Exact::orient2d(p[tr[0]], p[tr[1]], p[tr[2]]) <= 0)
      return fail("triangle " + std::to_string(t) + " is not strictly counter-clockwise");
    for (int i = 0; i < 3; ++i)
      if (!opposite.emplace(key(tr[i], tr[(i + 1) % 3]), tr[(i + 2) % 3]).second)
        return fail("a directed edge is used twice (triangle " + std::to_string(t) + ")");
  }
  for (uint32_t v : distinct)
    if (!used[v]) return fail("distinct point " + std::to_string(v) + " is not a vertex");

  std::unordered_map<uint32_t, uint32_t> boundary_next;
  for (const auto& [k, w] : opposite) {
    const auto a = uint32_t(k >> 32), b = uint32_t(k);
    if (opposite.count(key(b, a))) {
      // Interior edge a → b with w on its left and z on its right: z must not be strictly
      // inside the circle of (a, b, w).
      if (a < b) {
        const uint32_t z = opposite.at(key(b, a));
        if (Exact::incircle(p[a], p[b], p[w], p[z]) > 0)
          return fail("edge " + std::to_string(a) + "-" + std::to_string(b) +
                      " is not locally Delaunay");
      }
    } else if (!boundary_next.emplace(a, b).second) {
      return fail("boundary vertex " + std::to_string(a) + " has two outgoing boundary edges");
    }
  }
  s.boundary = boundary_next.size();
  if (s.boundary < 3) return fail("boundary has fewer than three edges");
  // One cycle through every boundary edge, turning left or straight at each vertex.
  const uint32_t start = boundary_next.begin()->first;
  uint32_t v = start;
  for (std::size_t steps = 0;; ++steps) {
    if (steps > s.boundary) return fail("boundary is not a single cycle");
    const auto it = boundary_next.find(v);
    if (it == boundary_next.end()) return fail("boundary is open at " + std::to_string(v));
    const uint32_t w = it->second;
    const auto jt = boundary_next.find(w);
    if (jt == boundary_next.end()) return fail("boundary is open at " + std::to_string(w));
    if (Exact::orient2d(p[v], p[w], p[jt->second]) < 0)
      return fail("boundary turns right at " + std::to_string(w));
    v = w;
    if (v == start) {
      if (steps + 1 != s.boundary) return fail("boundary has more than one cycle");
      break;
    }
  }
  if (mesh.triangles.size() != 2 * s.distinct - s.boundary - 2)
    return fail("T = " + std::to_string(mesh.triangles.size()) +
                " but 2m - b - 2 = " + std::to_string(2 * s.distinct - s.boundary - 2));
  if (all_inside)
    for (const auto& [a, b] : boundary_next)
      for (uint32_t q : distinct)
        if (Exact::orient2d(p[a], p[b], p[q]) < 0)
          return fail("point " + std::to_string(q) + " lies outside boundary edge " +
                      std::to_string(a) + "-" + std::to_string(b));
  return s;
}

}  // namespace

TEST_CASE("fewer than three distinct points give no triangles", "[impl][sweep]") {
  for (std::size_t n = 0; n < 3; ++n) {
    Input in = of(std::vector<Point>(n, Point{1, 2}));
    Mesh m = triangulate(in);
    CHECK(m.triangles.empty());
    CHECK(m.vertices == in.points);
  }
  Input copies = of({{1, 2}, {3, 4}, {1, 2}, {3, 4}, {-0.0, 0.0}, {0.0, -0.0}});
  copies.points.resize(4);
  CHECK(triangulate(copies).triangles.empty());
}

TEST_CASE("a non-finite coordinate is refused, not triangulated", "[impl][sweep]") {
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    Input in = of({{0, 0}, {1, 0}, {0, 1}, {bad, 0.5}, {0.25, 0.25}});
    CHECK_THROWS_AS(triangulate(in), std::runtime_error);
  }
}

TEST_CASE("small configurations", "[impl][sweep]") {
  SECTION("one triangle, either orientation, comes out counter-clockwise") {
    for (auto pts :
         {std::vector<Point>{{0, 0}, {1, 0}, {0, 1}}, std::vector<Point>{{0, 0}, {0, 1}, {1, 0}}}) {
      Input in = of(pts);
      Mesh m = triangulate(in);
      REQUIRE(m.triangles.size() == 1);
      CHECK(verify(in, m, true).error == "");
    }
  }
  SECTION("three collinear points, and with copies") {
    CHECK(triangulate(of({{0, 0}, {1, 1}, {2, 2}})).triangles.empty());
    CHECK(triangulate(of({{2, 2}, {0, 0}, {2, 2}, {1, 1}, {0, 0}})).triangles.empty());
  }
  SECTION("a square (cocircular) gives two triangles") {
    Input in = of({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    Mesh m = triangulate(in);
    CHECK(m.triangles.size() == 2);
    CHECK(verify(in, m, true).error == "");
  }
  SECTION("a point on a hull edge becomes a vertex") {
    Input in = of({{0, 0}, {4, 0}, {2, 3}, {2, 0}});
    Mesh m = triangulate(in);
    Summary s = verify(in, m, true);
    CHECK(s.error == "");
    CHECK(s.boundary == 4);
    CHECK(m.triangles.size() == 2);
  }
  SECTION("four points with one inside") {
    Input in = of({{0, 0}, {4, 0}, {0, 4}, {1, 1}});
    Mesh m = triangulate(in);
    CHECK(m.triangles.size() == 3);
    CHECK(verify(in, m, true).error == "");
  }
  SECTION("duplicates name the first copy, signed zeros included") {
    Input in = of({{0.0, 0.0}, {1, 0}, {-0.0, -0.0}, {0, 1}, {1, 0}, {0, 1}, {0.0, -0.0}, {1, 1}});
    Mesh m = triangulate(in);
    Summary s = verify(in, m, true);
    CHECK(s.error == "");
    CHECK(s.distinct == 4);
    CHECK(m.triangles.size() == 2);
    for (const auto& t : m.triangles)
      for (uint32_t v : t) CHECK((v == 0 || v == 1 || v == 3 || v == 7));
  }
}

TEST_CASE("collinear input gives no triangles", "[impl][sweep]") {
  for (std::size_t n : {3, 10, 1000}) {
    CHECK(triangulate(family("collinear", n)).triangles.empty());
    CHECK(triangulate(family("collinear", n), Kernel::exact).triangles.empty());
  }
  // A line through huge and tiny magnitudes, decided exactly.
  std::vector<Point> line;
  for (int e = -1000; e <= 1000; e += 50) line.push_back({std::ldexp(3.0, e), std::ldexp(-5.0, e)});
  line.push_back(line[3]);
  CHECK(triangulate(of(line)).triangles.empty());
}

TEST_CASE("points collinear with hull edges are hull vertices", "[impl][sweep]") {
  for (std::size_t n : {8, 40, 400, 4000}) {
    INFO("n = " << n);
    Input in = family("collinear-hull", n);
    std::size_t on_square = 0;
    {
      auto first = first_copy(in.points);
      for (uint32_t i = 0; i < in.points.size(); ++i) {
        const Point& q = in.points[i];
        if (first[i] == i && (q.x == 0 || q.y == 0 || q.x == 1024 || q.y == 1024)) ++on_square;
      }
    }
    Mesh m = triangulate(in);
    Summary s = verify(in, m, n <= 400);
    CHECK(s.error == "");
    CHECK(s.boundary == on_square);
  }
  // A triangle with many points on every side and none inside.
  std::vector<Point> pts;
  for (int i = 0; i <= 64; ++i) {
    pts.push_back({double(i), 0});
    pts.push_back({64 - double(i) / 2, double(i)});
    pts.push_back({32 - double(i) / 2, 64 - double(i)});
  }
  Input in = of(pts);
  Mesh m = triangulate(in);
  Summary s = verify(in, m, true);
  CHECK(s.error == "");
  CHECK(s.boundary == s.distinct);
}

TEST_CASE("every family certifies with the Robust and Exact kernels", "[impl][sweep]") {
  for (const auto& f : fuzz::families()) {
    if (f.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : {3, 4, 5, 7, 10, 31, 100, 300, 1000, 5000}) {
      for (Kernel k : {Kernel::robust, Kernel::exact}) {
        if (k == Kernel::exact && n > 1000) continue;
        Input in = f.generate(n, 7 + n);
        INFO(f.name << " n=" << n << " kernel=" << (k == Kernel::exact ? "exact" : "robust"));
        Mesh m = triangulate(in, k);
        CHECK(verify(in, m, n <= 1000).error == "");
      }
    }
  }
}

TEST_CASE("small degenerate sets: lattices with copies, lines, circles, magnitudes",
          "[impl][sweep]") {
  // Tiny lattices make collinear triples, cocircular quadruples, copies and near-ties of the
  // radial order everywhere, so points land inside, on hull edges and on interior edges.
  std::mt19937_64 rng(2024);
  auto below = [&](uint64_t k) { return rng() % k; };
  for (int round = 0; round < 3000; ++round) {
    const std::size_t n = 3 + below(40);
    const int side = 2 + int(below(5));
    const int shape = int(below(5));
    const int exponent = int(below(3)) == 0 ? int(below(2001)) - 1000 : 0;
    std::vector<Point> pts;
    for (std::size_t i = 0; i < n; ++i) {
      double x = double(below(side)), y = double(below(side));
      if (shape == 1) y = x;  // a line, plus a few off it
      if (shape == 1 && below(8) == 0) y = double(below(side));
      if (shape == 2) {  // the lattice points of radius 5
        static const Point c5[] = {{5, 0},   {4, 3},   {3, 4},  {0, 5},  {-3, 4}, {-4, 3}, {-5, 0},
                                   {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}, {0, 0}};
        x = c5[below(13)].x, y = c5[below(13)].y;
      }
      if (shape == 3 && below(2) == 0) x = -x;  // signed zeros on the axis
      if (shape == 4) {  // ulp lattices around far-apart centres: the radial order's keys tie
        static const Point centres[] = {{0.25, 0.25}, {0.75, 0.5}, {0.5, 0.875}, {0.125, 0.75}};
        const Point c = centres[below(4)];
        pts.push_back({c.x + x * 0x1p-54, c.y + y * 0x1p-54});
        continue;
      }
      pts.push_back({std::ldexp(x, exponent), std::ldexp(y, exponent)});
    }
    if (shape == 3 && n > 4) pts[n - 1] = {-0.0, -0.0};
    Input in = of(pts);
    INFO("round " << round << " n=" << n << " shape " << shape << " exponent " << exponent);
    for (Kernel k : {Kernel::robust, Kernel::exact}) {
      const std::string error = verify(in, triangulate(in, k), true).error;
      REQUIRE(error == "");
    }
  }
}

TEST_CASE("larger inputs certify", "[impl][sweep]") {
  for (const char* name : {"uniform", "grid", "rounded-circle", "kettner", "mixed-magnitudes",
                           "clusters", "grid-duplicates"}) {
    INFO(name);
    Input in = family(name, 30000, 3);
    Mesh m = triangulate(in);
    CHECK(verify(in, m, false).error == "");
  }
}

TEST_CASE("the same input gives the same mesh", "[impl][sweep]") {
  for (const char* name : {"uniform", "grid", "mixture", "rounded-circle"}) {
    Input in = family(name, 3000, 11);
    CHECK(triangulate(in).triangles == triangulate(in).triangles);
    CHECK(triangulate(in, Kernel::exact).triangles == triangulate(in).triangles);  // same signs
  }
}

TEST_CASE("reversing the input order keeps the hull", "[impl][sweep]") {
  // Another input order may give another mesh, but the same boundary (collinear points included).
  Input in = family("collinear-hull", 2000, 5);
  Summary a = verify(in, triangulate(in), false);
  std::reverse(in.points.begin(), in.points.end());
  Summary b = verify(in, triangulate(in), false);
  CHECK(a.error == "");
  CHECK(b.error == "");
  CHECK(a.boundary == b.boundary);
}

TEST_CASE("the naive kernel never hangs or crashes", "[impl][sweep]") {
  for (const auto& f : fuzz::families()) {
    if (f.pslg) continue;  // point sets only: segments are not read here
    Input in = f.generate(2000, 5);
    INFO(f.name);
    try {
      Mesh m = triangulate(in, Kernel::naive);
      CHECK(m.vertices.size() == in.points.size());
      for (const auto& t : m.triangles)
        for (uint32_t v : t) CHECK(v < in.points.size());
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).rfind("sweep: ", 0) == 0);
    }
  }
}

TEST_CASE("a step budget stops a walk that the naive kernel sends in circles", "[impl][sweep]") {
  // Points a few ulps apart make plain-double orientations inconsistent, and the point-location
  // walk can then cycle; its budget (the triangle count) must end it with a message. Which of
  // these inputs trips it depends on rounding, so we only ask that some of them do.
  int budget_errors = 0;
  for (uint64_t seed : {1, 2, 3, 7})
    for (std::size_t n : {1000, 10000}) {
      try {
        triangulate(family("clusters", n, seed), Kernel::naive);
      } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        INFO(what);
        CHECK(what.rfind("sweep: ", 0) == 0);
        budget_errors += what.find("exceeded its step budget") != std::string::npos;
      }
    }
  CHECK(budget_errors > 0);
}
