// Tests of `lift` with checks of our own: everything is derived from the triangle list, and
// every sign is decided by predicates::Exact, whatever kernel the triangulation ran with.
//
// certify() accepts a mesh only if: the vertices are the input points; every corner is the first
// copy of its point; every triangle is strictly counter-clockwise; every directed edge occurs
// once; every distinct point is a corner; every edge with a twin is locally Delaunay (exact,
// non-strict); the boundary edges (no twin) each have every input point on or left of them (so
// they bound the convex hull); and T = 2n − b − 2 (n distinct points, b boundary edges), which
// with the rest rules out holes and extra sheets.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fuzz/generators.h"
#include "impl/lift/insertion_order.h"
#include "impl/lift/lift.h"
#include "impl/lift/lift_detail.h"
#include "predicates/kernel.h"

namespace {

using circumspect::Input;
using circumspect::Kernel;
using circumspect::Mesh;
using circumspect::Options;
using circumspect::Point;
using circumspect::Triangle;
using circumspect::predicates::Exact;

Mesh run(const Input& in, Kernel kernel = Kernel::robust) {
  Options options;
  options.kernel = kernel;
  return circumspect::impl::lift(in, options);
}

Input of(std::vector<Point> p) {
  Input in;
  in.points = std::move(p);
  return in;
}

// For every point, the index of its first copy (equal coordinates; -0.0 == 0.0).
std::vector<uint32_t> first_copy(const std::vector<Point>& p) {
  std::vector<uint32_t> idx(p.size());
  std::iota(idx.begin(), idx.end(), 0u);
  std::stable_sort(idx.begin(), idx.end(), [&](uint32_t a, uint32_t b) {
    return p[a].x != p[b].x ? p[a].x < p[b].x : p[a].y < p[b].y;
  });
  std::vector<uint32_t> first(p.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    first[idx[i]] = i > 0 && p[idx[i]] == p[idx[i - 1]] ? first[idx[i - 1]] : idx[i];
  return first;
}

struct Verdict {
  std::string problem;  // empty when certified
  std::size_t boundary = 0;
};

// `hull_check` costs n·b orient2d calls: for small inputs only.
Verdict certify(const Input& in, const Mesh& m, bool hull_check = true) {
  const auto& p = in.points;
  auto fail = [](std::string s) { return Verdict{std::move(s)}; };
  if (m.vertices.size() != p.size()) return fail("vertex count is not the input's");
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!(m.vertices[i] == p[i])) return fail("vertex " + std::to_string(i) + " moved");
  if (!m.segments.empty()) return fail("segments in a point-set mesh");

  const auto first = first_copy(p);
  std::vector<uint32_t> distinct;
  for (uint32_t i = 0; i < p.size(); ++i)
    if (first[i] == i) distinct.push_back(i);
  bool collinear = true;
  for (std::size_t i = 2; i < distinct.size() && collinear; ++i)
    collinear = Exact::orient2d(p[distinct[0]], p[distinct[1]], p[distinct[i]]) == 0;
  if (collinear) return m.triangles.empty() ? Verdict{} : fail("triangles for collinear input");

  // Directed edges (from, to, opposite corner), sorted so a twin is found by binary search.
  struct Edge {
    uint32_t from, to, apex;
    bool operator<(const Edge& o) const { return from != o.from ? from < o.from : to < o.to; }
  };
  std::vector<Edge> edges;
  std::vector<char> corner(p.size(), 0);
  for (const Triangle& t : m.triangles) {
    for (uint32_t v : t) {
      if (v >= p.size()) return fail("corner out of range");
      if (first[v] != v) return fail("corner " + std::to_string(v) + " is a later copy");
      corner[v] = 1;
    }
    if (Exact::orient2d(p[t[0]], p[t[1]], p[t[2]]) <= 0)
      return fail("triangle " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
                  std::to_string(t[2]) + " is not counter-clockwise");
    for (int k = 0; k < 3; ++k) edges.push_back({t[k], t[(k + 1) % 3], t[(k + 2) % 3]});
  }
  for (uint32_t v : distinct)
    if (!corner[v]) return fail("distinct point " + std::to_string(v) + " is not a vertex");
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (!(edges[i - 1] < edges[i])) return fail("a directed edge occurs twice");

  Verdict v;
  for (const Edge& e : edges) {
    const auto twin = std::lower_bound(edges.begin(), edges.end(), Edge{e.to, e.from, 0});
    if (twin != edges.end() && twin->from == e.to && twin->to == e.from) {
      if (Exact::incircle(p[e.from], p[e.to], p[e.apex], p[twin->apex]) > 0)
        return fail("edge " + std::to_string(e.from) + "-" + std::to_string(e.to) +
                    " is not locally Delaunay");
      continue;
    }
    ++v.boundary;
    if (hull_check)
      for (uint32_t q : distinct)
        if (Exact::orient2d(p[e.from], p[e.to], p[q]) < 0)
          return fail("point " + std::to_string(q) + " outside boundary edge " +
                      std::to_string(e.from) + "-" + std::to_string(e.to));
  }
  if (m.triangles.size() + v.boundary + 2 != 2 * distinct.size())
    return fail("T = " + std::to_string(m.triangles.size()) + ", 2n - b - 2 = " +
                std::to_string(2 * distinct.size() - v.boundary - 2));
  return v;
}

}  // namespace

TEST_CASE("lift: no triangles for fewer than three distinct points") {
  for (std::size_t n = 0; n < 3; ++n) {
    std::vector<Point> p;
    for (std::size_t i = 0; i < n; ++i) p.push_back({double(i), -double(i)});
    const Mesh m = run(of(p));
    CHECK(m.triangles.empty());
    CHECK(m.vertices.size() == n);
  }
  CHECK(run(of({{2, 2}, {2, 2}, {2, 2}})).triangles.empty());
  CHECK(run(of({{0.0, 0.0}, {-0.0, 0.0}, {0.0, -0.0}, {1, 3}, {1, 3}})).triangles.empty());
}

TEST_CASE("lift: three and four points") {
  for (const auto& pts : std::vector<std::vector<Point>>{
           {{0, 0}, {1, 0}, {0, 1}},            // counter-clockwise
           {{0, 0}, {0, 1}, {1, 0}},            // clockwise
           {{0, 0}, {1, 0}, {1, 1}, {0, 1}},    // a square: cocircular, two triangles
           {{0, 0}, {6, 0}, {0, 6}, {1, 1}},    // a point inside: three triangles
           {{0, 0}, {1, 0}, {2, 0}, {1, -3}},   // a collinear hull point: two triangles
           {{1, 0}, {0, 0}, {2, 0}, {1, 1}},    // the same with the middle point first
           {{0, 0}, {2, 0}, {0, 2}, {1, 1}}}) {  // a point on the hypotenuse
    const Input in = of(pts);
    const Mesh m = run(in);
    INFO("first point " << pts[0].x << " " << pts[0].y << ", " << pts.size() << " points");
    const Verdict v = certify(in, m);
    CHECK(v.problem == "");
    CHECK(m.triangles.size() == 2 * pts.size() - v.boundary - 2);
  }
  CHECK(run(of({{0, 0}, {1, 0}, {1, 1}, {0, 1}})).triangles.size() == 2);
  CHECK(run(of({{0, 0}, {6, 0}, {0, 6}, {1, 1}})).triangles.size() == 3);
}

TEST_CASE("lift: collinear input gives no triangles") {
  for (std::size_t n : {3, 4, 5, 8, 100, 2000}) {
    std::vector<Point> horizontal, vertical, sloped;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = double((i * 7919) % n) - double(n / 3);
      horizontal.push_back({t, 0.5});
      vertical.push_back({-2, t});
      sloped.push_back({t * 0.25, 3 - t * 0.75});
    }
    for (Kernel k : {Kernel::robust, Kernel::exact}) {
      CHECK(run(of(horizontal), k).triangles.empty());
      CHECK(run(of(vertical), k).triangles.empty());
      CHECK(run(of(sloped), k).triangles.empty());
    }
  }
}

TEST_CASE("lift: many collinear points before the first point off their line") {
  // The initial simplex scans past the whole line; those points are inserted afterwards, and
  // the ones between the simplex's first two corners lie on a hull edge.
  for (std::size_t k : {2, 3, 10, 200}) {
    std::vector<Point> p;
    for (std::size_t i = 0; i < k; ++i) p.push_back({double((i * 37) % k), 0});
    p.push_back({0.5, 1});
    p.push_back({double(k) / 2, -2});
    const Input in = of(p);
    INFO("k = " << k);
    CHECK(certify(in, run(in)).problem == "");
    CHECK(certify(in, run(in, Kernel::exact)).problem == "");
  }
}

TEST_CASE("lift: duplicates name the first copy") {
  std::vector<Point> p = {{0, 0}, {3, 0}, {0, 3}, {3, 3}, {1, 2}};
  const std::size_t base = p.size();
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t i = 0; i < base; ++i) p.push_back(p[(i + r) % base]);
  p.insert(p.begin(), Point{3, 3});   // index 0 is now the first copy of (3, 3)
  p.push_back({-0.0, -0.0});          // a copy of (0, 0)
  const Input in = of(p);
  for (Kernel k : {Kernel::robust, Kernel::exact}) {
    const Mesh m = run(in, k);
    CHECK(certify(in, m).problem == "");
    CHECK(m.triangles.size() == 4);
    for (const Triangle& t : m.triangles)
      for (uint32_t v : t) CHECK(v <= 5);
  }
}

TEST_CASE("lift: cocircular points") {
  SECTION("a lattice circle: every point on one circle, a fan of n - 2 triangles") {
    for (int64_t r : {5, 25, 65, 325, 1105}) {
      const Input in = of(circumspect::fuzz::lattice_circle(r));
      const Mesh m = run(in);
      INFO("r = " << r << ", " << in.points.size() << " points");
      const Verdict v = certify(in, m);
      CHECK(v.problem == "");
      CHECK(v.boundary == in.points.size());
      CHECK(m.triangles.size() == in.points.size() - 2);
    }
  }
  SECTION("integer grids: every unit square cocircular") {
    for (int side : {2, 3, 7, 31}) {
      std::vector<Point> p;
      for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j) p.push_back({double((i * 5) % side), double(j)});
      const Input in = of(p);
      for (Kernel k : {Kernel::robust, Kernel::exact}) {
        const Mesh m = run(in, k);
        INFO("side = " << side);
        const Verdict v = certify(in, m);
        CHECK(v.problem == "");
        CHECK(v.boundary == std::size_t(4 * (side - 1)));
        CHECK(m.triangles.size() == std::size_t(2 * (side - 1) * (side - 1)));
      }
    }
  }
}

TEST_CASE("lift: every generator family certifies") {
  for (const auto& family : circumspect::fuzz::families()) {
    if (family.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : {1, 3, 4, 10, 100, 1000}) {
      const Input in = family.generate(n, 7);
      for (Kernel k : {Kernel::robust, Kernel::exact}) {
        INFO(family.name << " n = " << n << " kernel " << int(k));
        Mesh m;
        REQUIRE_NOTHROW(m = run(in, k));
        CHECK(certify(in, m, n <= 100).problem == "");
      }
    }
  }
}

TEST_CASE("lift: larger inputs certify (no hull scan)") {
  for (const char* name : {"uniform", "grid", "grid-duplicates", "collinear-hull", "convex",
                           "nested-circles", "mixture", "clusters"}) {
    const auto* family = circumspect::fuzz::find_family(name);
    REQUIRE(family != nullptr);
    const Input in = family->generate(20000, 3);
    INFO(name);
    CHECK(certify(in, run(in), false).problem == "");
  }
}

TEST_CASE("lift: deterministic") {
  for (const char* name : {"uniform", "grid", "mixture"}) {
    const Input in = circumspect::fuzz::find_family(name)->generate(5000, 11);
    const Mesh a = run(in), b = run(in);
    CHECK(a.triangles == b.triangles);
  }
}

TEST_CASE("lift: the naive kernel ends, with a mesh or an error") {
  for (const auto& family : circumspect::fuzz::families()) {
    if (family.pslg) continue;  // point sets only: segments are not read here
    const Input in = family.generate(300, 5);
    INFO(family.name);
    try {
      (void)run(in, Kernel::naive);
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).rfind("lift: ", 0) == 0);
    }
  }
}

TEST_CASE("lift: step budgets throw, naming the loop") {
  const Input in = circumspect::fuzz::find_family("uniform")->generate(500, 1);
  namespace d = circumspect::impl::lift_detail;
  try {
    (void)d::lift(in, Options{}, d::Budgets{1, 64, 0});
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("facet budget") != std::string::npos);
  }
  try {
    (void)d::lift(in, Options{}, d::Budgets{64, 0, 10});
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("relocation budget") != std::string::npos);
  }
  // The default budgets are not reached.
  CHECK(certify(in, d::lift(in, Options{}, d::Budgets{})).problem == "");
}

namespace {

// Each triangle rotated to start at its smallest index, then sorted: equal for two meshes with
// the same triangles in any order and rotation.
std::vector<Triangle> canonical(std::vector<Triangle> tris) {
  for (Triangle& t : tris)
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(tris.begin(), tris.end());
  return tris;
}

}  // namespace

TEST_CASE("lift: metamorphic relations") {
  const Input base = circumspect::fuzz::find_family("uniform")->generate(3000, 9);
  const auto reference = canonical(run(base).triangles);
  SECTION("scaling by 2^k changes nothing, not even the order of the output") {
    for (int k : {-30, -1, 7, 40}) {
      Input scaled = base;
      for (Point& p : scaled.points) p = {std::ldexp(p.x, k), std::ldexp(p.y, k)};
      CHECK(run(scaled).triangles == run(base).triangles);
    }
  }
  SECTION("an exact translation gives the same triangles (random points: unique Delaunay)") {
    // On multiples of 2^-40 in [0, 1) a shift by 8 or -4 is exact (44 significant bits).
    Input snapped = base;
    for (Point& p : snapped.points)
      p = {std::ldexp(std::floor(std::ldexp(p.x, 40)), -40),
           std::ldexp(std::floor(std::ldexp(p.y, 40)), -40)};
    Input moved = snapped;
    for (Point& p : moved.points) p = {p.x + 8, p.y - 4};
    CHECK(canonical(run(moved).triangles) == canonical(run(snapped).triangles));
  }
  SECTION("a permutation gives the same triangles, renamed") {
    const std::size_t n = base.points.size();
    std::vector<uint32_t> to(n);  // input index i goes to index to[i]
    for (std::size_t i = 0; i < n; ++i) to[i] = uint32_t((i * 1237) % n);  // 1237 ⟂ 3000
    Input permuted = base;
    for (std::size_t i = 0; i < n; ++i) permuted.points[to[i]] = base.points[i];
    auto renamed = reference;
    for (Triangle& t : renamed)
      for (uint32_t& v : t) v = to[v];
    CHECK(canonical(run(permuted).triangles) == canonical(renamed));
  }
}

TEST_CASE("lift: the insertion order") {
  namespace d = circumspect::impl::lift_detail;
  SECTION("the Hilbert index is a bijection whose consecutive cells are neighbours") {
    for (int bits : {1, 2, 3, 5}) {
      const uint32_t side = 1u << bits;
      std::vector<std::pair<uint32_t, uint32_t>> cell(side * side, {side, side});
      for (uint32_t x = 0; x < side; ++x)
        for (uint32_t y = 0; y < side; ++y) {
          const uint32_t h = d::hilbert_index(x, y, bits);
          REQUIRE(h < side * side);
          CHECK(cell[h].first == side);  // not taken twice
          cell[h] = {x, y};
        }
      for (std::size_t h = 1; h < cell.size(); ++h) {
        const auto [x0, y0] = cell[h - 1];
        const auto [x1, y1] = cell[h];
        CHECK((x0 > x1 ? x0 - x1 : x1 - x0) + (y0 > y1 ? y0 - y1 : y1 - y0) == 1);
      }
    }
  }
  SECTION("the order is a permutation, the same on every call") {
    for (const char* name : {"uniform", "huge", "mixed-magnitudes", "signed-zeros"}) {
      const Input in = circumspect::fuzz::find_family(name)->generate(5000, 2);
      const auto order = d::brio_order(in.points);
      INFO(name);
      CHECK(order == d::brio_order(in.points));
      std::vector<uint32_t> sorted = order;
      std::sort(sorted.begin(), sorted.end());
      std::vector<uint32_t> ids(in.points.size());
      std::iota(ids.begin(), ids.end(), 0u);
      CHECK(sorted == ids);
    }
  }
}
