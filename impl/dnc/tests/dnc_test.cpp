// Tests of dnc through its own eyes: the checks below derive everything from the triangle list
// and decide every sign with predicates::Exact (never with the kernel the run used).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fuzz/generators.h"
#include "impl/dnc/dnc.h"
#include "impl/dnc/dnc_impl.h"
#include "predicates/kernel.h"

namespace {

using circumspect::Input;
using circumspect::Kernel;
using circumspect::Mesh;
using circumspect::Options;
using circumspect::Point;
using circumspect::predicates::Exact;

Mesh run(const Input& in, Kernel k = Kernel::robust) {
  Options o;
  o.kernel = k;
  return circumspect::impl::dnc(in, o);
}

Input points(std::vector<Point> p) {
  Input in;
  in.points = std::move(p);
  return in;
}

// Index of the first copy of every point.
std::vector<uint32_t> first_copies(const std::vector<Point>& p) {
  std::vector<uint32_t> idx(p.size());
  for (uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](uint32_t a, uint32_t b) {
    return p[a].x < p[b].x || (p[a].x == p[b].x && p[a].y < p[b].y);
  });
  std::vector<uint32_t> first(p.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    first[idx[i]] = (i > 0 && p[idx[i]] == p[idx[i - 1]]) ? first[idx[i - 1]] : idx[i];
  return first;
}

bool all_collinear(const std::vector<Point>& p, const std::vector<uint32_t>& first) {
  std::vector<uint32_t> d;
  for (uint32_t i = 0; i < p.size(); ++i)
    if (first[i] == i) d.push_back(i);
  if (d.size() < 3) return true;
  for (std::size_t i = 2; i < d.size(); ++i)
    if (Exact::orient2d(p[d[0]], p[d[1]], p[d[i]]) != 0) return false;
  return true;
}

// Returns an empty string when the mesh is a Delaunay triangulation of the input, else the
// first reason it is not. `hull_check` adds an O(n·h) test that no point lies outside a boundary
// edge (so the triangles cover the convex hull).
std::string verify(const Input& in, const Mesh& m, bool hull_check) {
  const auto& p = in.points;
  if (m.vertices.size() != p.size()) return "vertex count differs from the input";
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!(m.vertices[i] == p[i]) || std::signbit(m.vertices[i].x) != std::signbit(p[i].x))
      return "vertex " + std::to_string(i) + " is not the input point";
  if (!m.segments.empty()) return "segments not empty";
  const auto first = first_copies(p);
  std::size_t distinct = 0;
  for (uint32_t i = 0; i < p.size(); ++i) distinct += first[i] == i;
  if (all_collinear(p, first))
    return m.triangles.empty() ? "" : "triangles for collinear or too few points";

  std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge;  // directed edge -> opposite vertex
  std::vector<char> used(p.size(), 0);
  for (const auto& t : m.triangles) {
    for (uint32_t v : t) {
      if (v >= p.size()) return "index out of range";
      if (first[v] != v) return "triangle uses a duplicate copy " + std::to_string(v);
      used[v] = 1;
    }
    if (Exact::orient2d(p[t[0]], p[t[1]], p[t[2]]) <= 0) return "triangle not counter-clockwise";
    for (int k = 0; k < 3; ++k)
      if (!edge.emplace(std::pair{t[k], t[(k + 1) % 3]}, t[(k + 2) % 3]).second)
        return "directed edge twice";
  }
  for (uint32_t i = 0; i < p.size(); ++i)
    if (first[i] == i && !used[i]) return "distinct point " + std::to_string(i) + " unused";
  std::size_t boundary = 0;
  std::vector<std::pair<uint32_t, uint32_t>> hull;
  for (const auto& [e, c] : edge) {
    const auto twin = edge.find({e.second, e.first});
    if (twin == edge.end()) {
      ++boundary;
      hull.push_back(e);
      continue;
    }
    if (Exact::incircle(p[e.first], p[e.second], p[c], p[twin->second]) > 0)
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
             " not locally Delaunay";
  }
  if (m.triangles.size() != 2 * distinct - boundary - 2)
    return "T = " + std::to_string(m.triangles.size()) + " but 2n - b - 2 = " +
           std::to_string(2 * distinct - boundary - 2);
  if (hull_check)
    for (const auto& [a, b] : hull)
      for (uint32_t i = 0; i < p.size(); ++i)
        if (Exact::orient2d(p[a], p[b], p[i]) < 0) return "point outside a boundary edge";
  return "";
}

}  // namespace

TEST_CASE("dnc: fewer than three distinct points give no triangles") {
  for (std::size_t n = 0; n < 3; ++n) {
    std::vector<Point> p;
    for (std::size_t i = 0; i < n; ++i) p.push_back({double(i), double(i * i)});
    const Mesh m = run(points(p));
    CHECK(m.triangles.empty());
    CHECK(m.vertices.size() == n);
  }
  CHECK(run(points({{1, 1}, {1, 1}, {1, 1}, {2, 3}, {2, 3}})).triangles.empty());
  CHECK(run(points({{0.0, 0.0}, {-0.0, 0.0}, {0.0, -0.0}, {5, 5}})).triangles.empty());
}

TEST_CASE("dnc: three and four points") {
  const Mesh ccw = run(points({{0, 0}, {1, 0}, {0, 1}}));
  REQUIRE(ccw.triangles.size() == 1);
  const Mesh cw = run(points({{0, 0}, {0, 1}, {1, 0}}));
  REQUIRE(cw.triangles.size() == 1);
  CHECK(Exact::orient2d(cw.vertices[cw.triangles[0][0]], cw.vertices[cw.triangles[0][1]],
                        cw.vertices[cw.triangles[0][2]]) > 0);
  // A square is cocircular: either diagonal, two triangles.
  const Input square = points({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  CHECK(run(square).triangles.size() == 2);
  CHECK(verify(square, run(square), true).empty());
  // A point inside a triangle: three triangles.
  const Input inner = points({{0, 0}, {4, 0}, {0, 4}, {1, 1}});
  CHECK(run(inner).triangles.size() == 3);
  CHECK(verify(inner, run(inner), true).empty());
  // Three collinear points and one off the line: the middle one is on the hull.
  const Input hullmid = points({{0, 0}, {1, 0}, {2, 0}, {1, 5}});
  CHECK(run(hullmid).triangles.size() == 2);
  CHECK(verify(hullmid, run(hullmid), true).empty());
}

TEST_CASE("dnc: collinear input gives no triangles") {
  for (std::size_t n : {3, 4, 5, 7, 16, 33, 1000}) {
    std::vector<Point> h, v, d;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = double((i * 7919) % n);
      h.push_back({t, 2});
      v.push_back({-3, t});
      d.push_back({t * 3, -t * 5 + 1});
    }
    CHECK(run(points(h)).triangles.empty());
    CHECK(run(points(v)).triangles.empty());
    CHECK(run(points(d)).triangles.empty());
    CHECK(run(points(d), Kernel::exact).triangles.empty());
  }
}

TEST_CASE("dnc: collinear chains merged with points off the line") {
  // Vertical columns (equal x) split lexicographically, chains that meet a triangle later.
  for (std::size_t k : {2, 3, 4, 5, 9, 17}) {
    std::vector<Point> p;
    for (std::size_t i = 0; i < k; ++i) p.push_back({0, double(i)});
    for (std::size_t i = 0; i < k; ++i) p.push_back({double(i + 1), 0});
    p.push_back({1, 1});
    const Input in = points(p);
    INFO("k = " << k);
    CHECK(verify(in, run(in), true) == "");
  }
}

TEST_CASE("dnc: duplicates reference the first copy") {
  std::vector<Point> p = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.25}};
  const std::size_t base = p.size();
  for (std::size_t i = 0; i < base; ++i) p.push_back(p[i]);
  p.insert(p.begin(), p[3]);  // index 0 is now the first copy of (1, 1)
  p.push_back({-0.0, -0.0});  // equals (0, 0)
  const Input in = points(p);
  const Mesh m = run(in);
  CHECK(verify(in, m, true) == "");
  for (const auto& t : m.triangles)
    for (uint32_t v : t) CHECK(v <= 5);
  bool zero_used = false, four_used = false;
  for (const auto& t : m.triangles)
    for (uint32_t v : t) {
      zero_used |= v == 0;
      four_used |= v == 4;
    }
  CHECK(zero_used);
  CHECK(!four_used);  // (1, 1) again
}

TEST_CASE("dnc: square grids have T = 2n - b - 2 with every boundary point") {
  for (std::size_t k : {2, 3, 4, 7, 10, 31}) {
    std::vector<Point> p;
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = 0; j < k; ++j) p.push_back({double(j), double(i)});
    const Mesh m = run(points(p));
    CHECK(m.triangles.size() == 2 * k * k - 4 * (k - 1) - 2);
    CHECK(verify(points(p), m, k <= 10) == "");
  }
}

TEST_CASE("dnc: a far point, a tight cluster, columns of equal x") {
  // The first quadtree cut leaves the far point alone on its side, so the cut must borrow a
  // neighbour; the cluster shares one cell and is cut again in its own bounding box.
  for (std::size_t n : {5, 40, 300, 3000}) {
    std::vector<Point> p;
    for (std::size_t i = 0; i < n; ++i)
      p.push_back({double((i * 7919) % 1009) / 1009.0, double((i * 104729) % 997) / 997.0});
    p.push_back({1e6, 3});
    const Input far = points(p);
    INFO("far point, n = " << n);
    CHECK(verify(far, run(far), n <= 300) == "");
    p.pop_back();
    p.insert(p.begin(), {-1e6, -3});
    const Input near = points(p);
    CHECK(verify(near, run(near), n <= 300) == "");
  }
  for (std::size_t n : {40, 200, 2000}) {
    std::vector<Point> p = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (std::size_t i = 0; i < n; ++i)
      p.push_back({0.5 + double(i % 37) * 0x1p-50, 0.5 + double(i / 37) * 0x1p-50});
    const Input cluster = points(p);
    INFO("cluster, n = " << n);
    CHECK(verify(cluster, run(cluster), n <= 200) == "");
    CHECK(verify(cluster, run(cluster, Kernel::exact), false) == "");
  }
  for (std::size_t cols : {1, 2, 3, 5}) {
    std::vector<Point> p;
    for (std::size_t c = 0; c < cols; ++c)
      for (std::size_t i = 0; i < 500; ++i) p.push_back({double(c) * 0.25, double((i * 31) % 500)});
    const Input in = points(p);
    INFO("columns: " << cols);
    CHECK(verify(in, run(in), false) == "");
  }
}

TEST_CASE("dnc: magnitudes from 2^-1074 to DBL_MAX") {
  std::vector<Point> p;
  for (int e = -1074; e <= 1000; e += 3) {
    p.push_back({std::ldexp(1.0, e), std::ldexp(1.0, -e / 2)});
    p.push_back({-std::ldexp(1.5, e / 3), std::ldexp(1.25, e)});
  }
  const Input in = points(p);
  CHECK(verify(in, run(in), true) == "");
  CHECK(verify(in, run(in, Kernel::exact), false) == "");
  // Sides that overflow a double: the cells are computed on halved coordinates.
  const double big = std::numeric_limits<double>::max();
  std::vector<Point> q = {{-big, -big}, {big, -big}, {big, big}, {-big, big}, {0, 0}};
  for (int i = 1; i < 200; ++i) {
    const double t = double((i * 7919) % 199) / 199.0 - 0.5;
    const double u = double((i * 337) % 199) / 199.0 - 0.5;
    q.push_back({t * big, u * big});
    q.push_back({std::ldexp(t, -1060), std::ldexp(u, -1060)});
  }
  const Input over = points(q);
  CHECK(verify(over, run(over), true) == "");
}

TEST_CASE("dnc: every generator family, robust and exact kernels") {
  for (const auto& f : circumspect::fuzz::families()) {
    if (f.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 13, 20, 50, 100, 257, 1000, 4000}) {
      for (uint64_t seed : {1, 7}) {
        const Input in = f.generate(n, seed);
        INFO(f.name << " n=" << n << " seed=" << seed);
        const Mesh m = run(in);
        CHECK(verify(in, m, n <= 1000) == "");
        if (n <= 257) CHECK(verify(in, run(in, Kernel::exact), false) == "");
      }
    }
  }
}

TEST_CASE("dnc: larger inputs", "[slow]") {
  for (const char* name : {"uniform", "grid", "grid-rotated", "clusters", "convex", "mixture",
                           "collinear-hull", "lattice-circle", "huge", "tiny"}) {
    const auto* f = circumspect::fuzz::find_family(name);
    REQUIRE(f != nullptr);
    const Input in = f->generate(60000, 3);
    INFO(name);
    CHECK(verify(in, run(in), false) == "");
  }
}

TEST_CASE("dnc: deterministic") {
  for (const char* name : {"uniform", "grid", "mixture"}) {
    const Input in = circumspect::fuzz::find_family(name)->generate(5000, 11);
    const Mesh a = run(in), b = run(in);
    CHECK(a.triangles == b.triangles);
  }
}

TEST_CASE("dnc: the naive kernel finishes or throws, never hangs") {
  for (const auto& f : circumspect::fuzz::families()) {
    if (f.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : {10, 100, 2000}) {
      const Input in = f.generate(n, 5);
      try {
        const Mesh m = run(in, Kernel::naive);
        for (const auto& t : m.triangles)
          for (uint32_t v : t) CHECK(v < in.points.size());
      } catch (const std::runtime_error&) {
      }
    }
  }
}

namespace {
// A kernel that calls every triple counter-clockwise: the lower-tangent walk never ends, and
// the step budget must stop it.
struct Liar {
  static int orient2d(const Point&, const Point&, const Point&) { return 1; }
  static int incircle(const Point&, const Point&, const Point&, const Point&) { return 1; }
  static int orient3d_lifted(const Point&, const Point&, const Point&, const Point&) { return 1; }
};
}  // namespace

TEST_CASE("dnc: a self-contradicting kernel exhausts a step budget") {
  std::vector<Point> p;
  for (int i = 0; i < 64; ++i) p.push_back({double(i % 8), double(i / 8)});
  const Input in = points(p);
  CHECK_THROWS_WITH(circumspect::impl::dnc_detail::run<Liar>(in),
                    Catch::Contains("step budget") && Catch::Contains("lower-tangent walk"));
}
