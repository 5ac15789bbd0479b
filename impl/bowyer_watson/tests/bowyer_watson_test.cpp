// Tests of the bowyer-watson triangulator, written against the mesh alone: every check derives
// its own adjacency from the triangle list and decides signs with predicates::Exact (never the
// kernel the triangulator ran with, when that was Robust; oracle/ and properties/ are off limits
// for impl/).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/options.h"
#include "core/types.h"
#include "fuzz/generators.h"
#include "impl/bowyer_watson/bowyer_watson.h"
#include "impl/bowyer_watson/brio.h"
#include "predicates/kernel.h"

using circumspect::Input;
using circumspect::Kernel;
using circumspect::Mesh;
using circumspect::Options;
using circumspect::Point;
using circumspect::predicates::Exact;
namespace impl = circumspect::impl;

namespace {

Mesh triangulate(const Input& in, Kernel kernel = Kernel::robust) {
  Options options;
  options.kernel = kernel;
  return impl::bowyer_watson(in, options);
}

Input points(std::vector<Point> pts) {
  Input in;
  in.points = std::move(pts);
  return in;
}

// first[i]: the lowest index with the coordinates of point i (-0.0 == 0.0).
std::vector<uint32_t> first_copies(const std::vector<Point>& pts) {
  std::vector<uint32_t> order(pts.size());
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](uint32_t a, uint32_t b) {
    if (pts[a].x != pts[b].x) return pts[a].x < pts[b].x;
    if (pts[a].y != pts[b].y) return pts[a].y < pts[b].y;
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<uint32_t> first(pts.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && pts[order[k]] == pts[order[k - 1]];
    first[order[k]] = same ? first[order[k - 1]] : order[k];
  }
  return first;
}

bool all_collinear(const std::vector<Point>& pts, const std::vector<uint32_t>& first) {
  std::vector<uint32_t> distinct;
  for (uint32_t i = 0; i < pts.size(); ++i)
    if (first[i] == i) distinct.push_back(i);
  if (distinct.size() < 3) return true;
  for (std::size_t k = 2; k < distinct.size(); ++k)
    if (Exact::orient2d(pts[distinct[0]], pts[distinct[1]], pts[distinct[k]]) != 0) return false;
  return true;
}

uint64_t edge_key(uint32_t a, uint32_t b) { return uint64_t{a} << 32 | b; }

// Everything a Delaunay triangulation of a point set must satisfy, checked from the triangles.
// Returns a description of the first violation, or "" when there is none.
std::string violations(const Input& in, const Mesh& mesh) {
  const auto& pts = in.points;
  const std::size_t n = pts.size();
  if (mesh.vertices.size() != n) return "vertices are not the input points";
  for (std::size_t i = 0; i < n; ++i)
    if (!(mesh.vertices[i] == pts[i])) return "vertex " + std::to_string(i) + " changed";
  if (!mesh.segments.empty()) return "segments in a point-set mesh";
  const auto first = first_copies(pts);
  std::size_t distinct = 0;
  for (uint32_t i = 0; i < n; ++i) distinct += first[i] == i;
  if (all_collinear(pts, first))
    return mesh.triangles.empty() ? "" : "triangles for a degenerate (collinear) input";

  // Indices, first copies, strict CCW, each directed edge once.
  std::unordered_map<uint64_t, uint32_t> apex;  // directed edge → the third corner
  apex.reserve(mesh.triangles.size() * 3);
  std::vector<char> used(n, 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (uint32_t v : tri) {
      if (v >= n) return "triangle " + std::to_string(t) + " has an index out of range";
      if (first[v] != v) return "triangle " + std::to_string(t) + " names a later duplicate";
      used[v] = 1;
    }
    if (Exact::orient2d(pts[tri[0]], pts[tri[1]], pts[tri[2]]) <= 0)
      return "triangle " + std::to_string(t) + " is not strictly counter-clockwise";
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = tri[i], b = tri[(i + 1) % 3], c = tri[(i + 2) % 3];
      if (!apex.emplace(edge_key(a, b), c).second)
        return "directed edge " + std::to_string(a) + "->" + std::to_string(b) + " twice";
    }
  }
  for (uint32_t i = 0; i < n; ++i)
    if (first[i] == i && !used[i]) return "point " + std::to_string(i) + " is not a vertex";

  // Boundary edges (no twin); each interior edge locally Delaunay (exact, non-strict).
  std::size_t boundary = 0;
  std::unordered_map<uint32_t, uint32_t> boundary_next;
  for (const auto& [key, c] : apex) {
    const uint32_t a = static_cast<uint32_t>(key >> 32), b = static_cast<uint32_t>(key);
    const auto twin = apex.find(edge_key(b, a));
    if (twin == apex.end()) {
      ++boundary;
      if (!boundary_next.emplace(a, b).second)
        return "vertex " + std::to_string(a) + " starts two boundary edges";
      continue;
    }
    if (Exact::incircle(pts[a], pts[b], pts[c], pts[twin->second]) > 0)
      return "edge " + std::to_string(a) + "-" + std::to_string(b) + " is not locally Delaunay";
  }
  // Euler for a triangulated convex polygon with b boundary vertices: T = 2n - b - 2.
  if (mesh.triangles.size() != 2 * distinct - boundary - 2)
    return "T = " + std::to_string(mesh.triangles.size()) +
           ", expected 2n - b - 2 = " + std::to_string(2 * distinct - boundary - 2);
  // The boundary is one cycle that never turns clockwise (a convex polygon, collinear hull
  // points kept as vertices) ...
  const uint32_t start = boundary_next.begin()->first;
  uint32_t prev = start, cur = boundary_next.at(start);
  std::size_t length = 1;
  while (cur != start) {
    const auto it = boundary_next.find(cur);
    if (it == boundary_next.end() || ++length > boundary) return "the boundary is not one cycle";
    if (Exact::orient2d(pts[prev], pts[cur], pts[it->second]) < 0)
      return "the boundary turns clockwise at " + std::to_string(cur);
    prev = cur;
    cur = it->second;
  }
  if (length != boundary) return "the boundary is more than one cycle";
  // ... holding every point (checked for small inputs: quadratic).
  if (n <= 3000) {
    for (const auto& [a, b] : boundary_next)
      for (uint32_t i = 0; i < n; ++i)
        if (Exact::orient2d(pts[a], pts[b], pts[i]) < 0)
          return "point " + std::to_string(i) + " is outside the hull edge " + std::to_string(a) +
                 "->" + std::to_string(b);
  }
  return "";
}

void require_delaunay(const Input& in, Kernel kernel = Kernel::robust) {
  const Mesh mesh = triangulate(in, kernel);
  const std::string why = violations(in, mesh);
  INFO(why);
  REQUIRE(why.empty());
}

}  // namespace

TEST_CASE("fewer than three distinct points give no triangles", "[bowyer_watson]") {
  for (std::size_t n = 0; n <= 2; ++n) {
    const Input in = points(std::vector<Point>(n, Point{1, 2}));
    const Mesh mesh = triangulate(in);
    CHECK(mesh.triangles.empty());
    CHECK(mesh.vertices.size() == n);
  }
  CHECK(triangulate(points({{0, 0}, {1, 0}})).triangles.empty());
  CHECK(triangulate(points({{0, 0}, {1, 0}, {0, 0}, {1, 0}, {-0.0, 0}})).triangles.empty());
  CHECK(triangulate(points(std::vector<Point>(50, Point{3, 3}))).triangles.empty());
}

TEST_CASE("collinear input gives no triangles", "[bowyer_watson]") {
  std::vector<Point> line;
  for (int i = 0; i < 200; ++i) line.push_back({i * 0.25, 3 - i * 0.5});
  line.push_back(line[7]);
  CHECK(triangulate(points(line)).triangles.empty());
  CHECK(triangulate(points(line), Kernel::exact).triangles.empty());
  CHECK(triangulate(points({{0, 0}, {1, 1}, {2, 2}})).triangles.empty());
}

TEST_CASE("a coordinate that is not finite is an error", "[bowyer_watson]") {
  const double bad[] = {std::nan(""), HUGE_VAL, -HUGE_VAL};
  for (double v : bad) {
    CHECK_THROWS_AS(triangulate(points({{0, 0}, {1, 0}, {0, 1}, {v, 2}})), std::invalid_argument);
    CHECK_THROWS_AS(triangulate(points({{0, 0}, {1, 0}, {0, 1}, {2, v}})), std::invalid_argument);
  }
}

TEST_CASE("three and four points", "[bowyer_watson]") {
  const Mesh cw = triangulate(points({{0, 0}, {0, 1}, {1, 0}}));
  REQUIRE(cw.triangles.size() == 1);
  CHECK(violations(points({{0, 0}, {0, 1}, {1, 0}}), cw).empty());
  require_delaunay(points({{0, 0}, {1, 0}, {0, 1}}));
  // A square: four cocircular points, either diagonal is right.
  const Input square = points({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  CHECK(triangulate(square).triangles.size() == 2);
  require_delaunay(square);
  // A point on the edge of the first triangle, a point inside, a point on a hull extension.
  require_delaunay(points({{0, 0}, {2, 0}, {0, 2}, {1, 0}}));
  require_delaunay(points({{0, 0}, {4, 0}, {0, 4}, {1, 1}}));
  require_delaunay(points({{0, 0}, {1, 0}, {0, 1}, {3, 0}}));
  require_delaunay(points({{0, 0}, {1, 0}, {2, 0}, {1, 5}}));
}

TEST_CASE("collinear points before the first triangle all become vertices", "[bowyer_watson]") {
  // Whatever the insertion order, the line's points are all vertices of a fan to the apex.
  for (int apex_at : {0, 5, 20, 40}) {
    std::vector<Point> pts;
    for (int i = 0; i < 40; ++i) pts.push_back({double(i), 2.0 * i});
    pts.insert(pts.begin() + apex_at, Point{-3, 7});
    const Input in = points(pts);
    const Mesh mesh = triangulate(in);
    CHECK(mesh.triangles.size() == 39);
    const std::string why = violations(in, mesh);
    INFO(why);
    CHECK(why.empty());
  }
}

TEST_CASE("duplicates reference their first copy", "[bowyer_watson]") {
  std::vector<Point> pts = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.25}};
  std::vector<Point> with_copies;
  // Copies before and after the original, -0.0 equal to 0.0.
  with_copies.push_back({3, 3});
  for (const Point& p : pts) with_copies.push_back(p);
  for (int r = 0; r < 20; ++r)
    for (const Point& p : pts) with_copies.push_back(r % 2 ? Point{p.x == 0 ? -0.0 : p.x, p.y} : p);
  with_copies.push_back({3, 3});
  const Input in = points(with_copies);
  const Mesh mesh = triangulate(in);
  const std::string why = violations(in, mesh);
  INFO(why);
  CHECK(why.empty());
  for (const auto& t : mesh.triangles)
    for (uint32_t v : t) CHECK(v <= 5);
}

TEST_CASE("every family triangulates to a Delaunay triangulation", "[bowyer_watson]") {
  for (const auto& family : circumspect::fuzz::families()) {
    if (family.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : {3u, 4u, 7u, 30u, 200u, 2000u}) {
      for (uint64_t seed : {1u, 7u}) {
        const Input in = family.generate(n, seed);
        for (Kernel kernel : {Kernel::robust, Kernel::exact}) {
          if (kernel == Kernel::exact && n > 200) continue;
          const Mesh mesh = triangulate(in, kernel);
          const std::string why = violations(in, mesh);
          INFO(family.name << " n=" << n << " seed=" << seed << ": " << why);
          CHECK(why.empty());
        }
      }
    }
  }
}

TEST_CASE("small random subsets of tiny lattices", "[bowyer_watson]") {
  // Collinear runs, cocircular quadruples, duplicates and hull-edge extensions in every
  // combination the random subsets hit: thousands of inputs of 3 to 40 points.
  uint64_t state = 2024;
  auto next = [&](uint64_t bound) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (state >> 33) % bound;
  };
  for (int trial = 0; trial < 4000; ++trial) {
    const int side = 2 + static_cast<int>(next(5));
    const std::size_t n = 3 + next(38);
    std::vector<Point> pts;
    for (std::size_t i = 0; i < n; ++i) {
      if (trial % 5 == 0) {
        const double k = double(next(side * 3));  // mostly on one line, a few off it
        pts.push_back(next(8) ? Point{k, 2 * k - 3}
                              : Point{double(next(side)), double(next(side))});
      } else {
        pts.push_back({double(next(side)), double(next(side))});
      }
    }
    const Input in = points(pts);
    for (Kernel kernel : {Kernel::robust, Kernel::exact}) {
      const std::string why = violations(in, triangulate(in, kernel));
      INFO("trial " << trial << ": " << why);
      REQUIRE(why.empty());
    }
  }
}

TEST_CASE("larger inputs of the hard families", "[bowyer_watson]") {
  for (const char* name : {"uniform", "grid", "grid-duplicates", "collinear-hull", "clusters",
                           "mixed-magnitudes", "rounded-circle", "nested-circles", "mixture"}) {
    const auto* family = circumspect::fuzz::find_family(name);
    REQUIRE(family != nullptr);
    const Input in = family->generate(30000, 3);
    const std::string why = violations(in, triangulate(in));
    INFO(name << ": " << why);
    CHECK(why.empty());
  }
}

TEST_CASE("the same input gives the same mesh", "[bowyer_watson]") {
  for (const char* name : {"uniform", "grid", "lattice-circle", "clusters"}) {
    const Input in = circumspect::fuzz::find_family(name)->generate(5000, 11);
    const Mesh a = triangulate(in), b = triangulate(in), c = triangulate(in, Kernel::exact);
    CHECK(a.triangles == b.triangles);
    CHECK(a.triangles == c.triangles);  // Robust and Exact agree on every sign
  }
}

TEST_CASE("scaling by 2^k gives the same mesh", "[bowyer_watson]") {
  // Scaling changes no coordinate comparison and no sign, nor the insertion order (which sees
  // magnitudes relative to the smallest one), so even the choice among cocircular
  // triangulations stays.
  const Input in = circumspect::fuzz::find_family("grid")->generate(2500, 5);
  const Mesh base = triangulate(in);
  for (double scale : {0x1p-600, 0x1p-3, 0x1p40, 0x1p700}) {
    Input scaled = in;
    for (Point& p : scaled.points) p = {p.x * scale, p.y * scale};
    CHECK(triangulate(scaled).triangles == base.triangles);
  }
}

TEST_CASE("exact translation gives the same triangles", "[bowyer_watson]") {
  // Random integer points (no four cocircular among these, so the Delaunay triangulation is
  // unique) and an exact integer translation: the same triangle set, perhaps listed otherwise.
  std::vector<Point> pts;
  uint64_t state = 12345;
  for (int i = 0; i < 3000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    pts.push_back({double(state >> 44), double((state >> 24) & 0xfffff)});
  }
  auto canonical = [](Mesh m) {
    for (auto& t : m.triangles)
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(m.triangles.begin(), m.triangles.end());
    return m.triangles;
  };
  const Input in = points(pts);
  const auto base = canonical(triangulate(in));
  Input moved = in;
  for (Point& p : moved.points) p = {p.x + 0x1p30, p.y - 0x1p33};
  const Mesh shifted = triangulate(moved);
  CHECK(violations(moved, shifted).empty());
  CHECK(canonical(shifted) == base);
}

TEST_CASE("points on hull edges and their extensions", "[bowyer_watson]") {
  // A square's sides filled in from both ends, then extended along their lines: each new
  // point either splits a hull edge or extends a collinear hull chain.
  std::vector<Point> pts = {{0, 0}, {8, 0}, {8, 8}, {0, 8}};
  for (int i = 1; i < 8; ++i) {
    pts.push_back({double(i), 0});
    pts.push_back({8, double(i)});
    pts.push_back({double(8 - i), 8});
    pts.push_back({0, double(8 - i)});
  }
  for (int i = 9; i < 14; ++i) pts.push_back({double(i), 0});
  for (int i = 1; i < 5; ++i) pts.push_back({-double(i), 8});
  require_delaunay(points(pts));
  require_delaunay(points(pts), Kernel::exact);
  std::reverse(pts.begin(), pts.end());
  require_delaunay(points(pts));
}

TEST_CASE("the naive kernel never hangs or crashes", "[bowyer_watson]") {
  // Naive may decide signs wrongly; the result is then a mesh (perhaps wrong) or an error that
  // names bowyer-watson, never a hang.
  for (const char* name :
       {"kettner", "rounded-circle", "grid-rotated", "clusters", "huge", "tiny"}) {
    const Input in = circumspect::fuzz::find_family(name)->generate(3000, 2);
    try {
      const Mesh mesh = triangulate(in, Kernel::naive);
      for (const auto& t : mesh.triangles)
        for (uint32_t v : t) CHECK(v < in.points.size());
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).find("bowyer-watson") != std::string::npos);
    }
  }
}

TEST_CASE("the checker of these tests catches broken meshes", "[bowyer_watson]") {
  // Random points in general position; the unique Delaunay triangulation, then three breakages.
  const Input in = circumspect::fuzz::find_family("uniform")->generate(300, 9);
  const Mesh good = triangulate(in);
  REQUIRE(violations(in, good).empty());
  Mesh reversed = good;
  std::swap(reversed.triangles[5][0], reversed.triangles[5][1]);
  CHECK(!violations(in, reversed).empty());
  Mesh missing = good;
  missing.triangles.erase(missing.triangles.begin() + 17);
  CHECK(!violations(in, missing).empty());
  // Flip one interior edge: still a valid triangulation, no longer Delaunay.
  Mesh flipped = good;
  std::map<std::pair<uint32_t, uint32_t>, std::size_t> owner;
  for (std::size_t t = 0; t < flipped.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
      owner[{flipped.triangles[t][i], flipped.triangles[t][(i + 1) % 3]}] = t;
  bool done = false;
  for (std::size_t t = 0; t < flipped.triangles.size() && !done; ++t) {
    for (int i = 0; i < 3 && !done; ++i) {
      const uint32_t a = flipped.triangles[t][i], b = flipped.triangles[t][(i + 1) % 3];
      const uint32_t c = flipped.triangles[t][(i + 2) % 3];
      const auto twin = owner.find({b, a});
      if (twin == owner.end()) continue;
      auto& other = flipped.triangles[twin->second];
      const uint32_t d = other[0] != a && other[0] != b   ? other[0]
                         : other[1] != a && other[1] != b ? other[1]
                                                          : other[2];
      const auto& p = in.points;
      // Flippable when the quadrilateral a, d, b, c is strictly convex.
      if (Exact::orient2d(p[c], p[a], p[d]) > 0 && Exact::orient2d(p[d], p[b], p[c]) > 0) {
        flipped.triangles[t] = {c, a, d};
        other = {d, b, c};
        done = true;
      }
    }
  }
  REQUIRE(done);
  CHECK(violations(in, flipped).find("locally Delaunay") != std::string::npos);
}

TEST_CASE("the Hilbert index is a curve of unit steps", "[bowyer_watson]") {
  using circumspect::impl::bowyer_watson_detail::hilbert_index;
  using circumspect::impl::bowyer_watson_detail::kCurveBits;
  // The finest 2^8 x 2^8 cells at the origin, and the coarsest 2^8 x 2^8 blocks of the grid:
  // each a permutation in which consecutive positions are side neighbours.
  for (int coarse = 0; coarse < 2; ++coarse) {
    const int shift = coarse ? kCurveBits - 8 : 0;
    std::vector<std::pair<int, int>> at(1 << 16, {-1, -1});
    for (int x = 0; x < 256; ++x)
      for (int y = 0; y < 256; ++y) {
        const uint32_t d = hilbert_index(uint32_t(x) << shift, uint32_t(y) << shift) >> (2 * shift);
        REQUIRE(d < at.size());
        REQUIRE(at[d].first == -1);
        at[d] = {x, y};
      }
    for (std::size_t d = 1; d < at.size(); ++d) {
      const int step =
          std::abs(at[d].first - at[d - 1].first) + std::abs(at[d].second - at[d - 1].second);
      REQUIRE(step == 1);
    }
  }
}

TEST_CASE("the insertion order is a permutation, round by round", "[bowyer_watson]") {
  namespace d = circumspect::impl::bowyer_watson_detail;
  for (const char* name : {"uniform", "mixed-magnitudes", "signed-zeros", "clusters"}) {
    const Input in = circumspect::fuzz::find_family(name)->generate(20000, 4);
    const auto words = d::brio_order(in.points, 99);
    REQUIRE(words.size() == in.points.size());
    std::vector<char> seen(words.size(), 0);
    for (std::size_t k = 0; k < words.size(); ++k) {
      const uint64_t i = words[k] & d::kIndexMask;
      REQUIRE(i < words.size());
      REQUIRE(!seen[i]);
      seen[i] = 1;
      if (k > 0) REQUIRE(words[k - 1] >> d::kIndexBits <= words[k] >> d::kIndexBits);
    }
    // The last round holds about three quarters of the points.
    const uint64_t last = words.back() >> (64 - d::kRoundBits);
    const auto in_last = std::count_if(
        words.begin(), words.end(), [&](uint64_t w) { return w >> (64 - d::kRoundBits) == last; });
    CHECK(in_last > 0.7 * words.size());
    CHECK(in_last < 0.8 * words.size());
  }
}
