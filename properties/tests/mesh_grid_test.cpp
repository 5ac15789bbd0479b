// MeshGrid (properties/mesh_grid.h): its queries are supersets of what a brute-force scan finds,
// on meshes of short and long triangles alike, and its fill stays linear in the triangles.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "properties/flat_vector.h"
#include "properties/mesh_grid.h"

using namespace circumspect;
using circumspect::properties::detail::FlatVector;
using circumspect::properties::detail::MeshGrid;

namespace {

double point_segment(const Point& w, const Point& p, const Point& q) {
  const double dx = q.x - p.x, dy = q.y - p.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((w.x - p.x) * dx + (w.y - p.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(w.x - (p.x + t * dx), w.y - (p.y + t * dy));
}

// Whether segments [a, b] and [c, d] cross or touch (floating point: the test's inputs keep
// clear of the degenerate cases by the margin below).
bool segments_meet(const Point& a, const Point& b, const Point& c, const Point& d) {
  auto orient = [](const Point& p, const Point& q, const Point& r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  return orient(a, b, c) * orient(a, b, d) <= 0 && orient(c, d, a) * orient(c, d, b) <= 0;
}

// The distance between the box [lo, hi] and the segment [p, q].
double box_segment(const Point& lo, const Point& hi, const Point& p, const Point& q) {
  auto inside = [&](const Point& w) {
    return lo.x <= w.x && w.x <= hi.x && lo.y <= w.y && w.y <= hi.y;
  };
  if (inside(p) || inside(q)) return 0;
  const Point corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Point &c0 = corners[i], &c1 = corners[(i + 1) % 4];
    if (segments_meet(p, q, c0, c1)) return 0;
    d = std::min({d, point_segment(c0, p, q), point_segment(p, c0, c1), point_segment(q, c0, c1)});
  }
  return d;
}

// Clearly within r (the grid's superset is of the points within r, up to rounding).
bool clearly_within(double distance, double r) { return distance <= r * (1 - 1e-9) - 1e-9; }

// A fan: vertex 0 at the origin, n + 1 vertices on the far side of [0, 1000] × [0, 1000], and
// the n long triangles between them, plus a 30 × 30 lattice of short ones below.
struct Fan {
  std::vector<Point> points;
  std::vector<Triangle> triangles;
};

Fan fan(uint32_t n) {
  Fan f;
  f.points.push_back({0, 0});
  for (uint32_t i = 0; i <= n; ++i) f.points.push_back({1000, 1000.0 * i / n});
  for (uint32_t i = 1; i <= n; ++i) f.triangles.push_back({0, i, i + 1});
  const uint32_t base = static_cast<uint32_t>(f.points.size());
  for (uint32_t y = 0; y < 30; ++y)
    for (uint32_t x = 0; x < 30; ++x) f.points.push_back({10.0 * x, -10.0 - 10.0 * y});
  for (uint32_t y = 0; y + 1 < 30; ++y)
    for (uint32_t x = 0; x + 1 < 30; ++x) {
      const uint32_t a = base + y * 30 + x;
      f.triangles.push_back({a, a + 1, a + 31});
      f.triangles.push_back({a, a + 31, a + 30});
    }
  return f;
}

}  // namespace

TEST_CASE("MeshGrid: queries hold every triangle and vertex a brute-force scan finds",
          "[properties]") {
  const Fan f = fan(2000);
  const FlatVector<Point> points(f.points.begin(), f.points.end());
  const FlatVector<Triangle> triangles(f.triangles.begin(), f.triangles.end());
  const MeshGrid grid(points, triangles);
  // Linear fill: before the levels, each long triangle of the fan sat in every cell of its box.
  CHECK(grid.triangle_entries() <= 4 * f.triangles.size());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-400, 1100), reach(0, 30);
  for (int query = 0; query < 300; ++query) {
    const Point p{coord(rng), coord(rng)};
    const Point q = query % 3 == 0 ? p : Point{coord(rng), coord(rng)};
    const double r = query % 5 == 0 ? 1e-3 : reach(rng);
    const std::vector<uint32_t> ts = grid.triangles_near(p, q, r);
    CHECK(std::is_sorted(ts.begin(), ts.end()));
    CHECK(std::adjacent_find(ts.begin(), ts.end()) == ts.end());
    for (uint32_t t = 0; t < f.triangles.size(); ++t) {
      const Point &a = f.points[f.triangles[t][0]], &b = f.points[f.triangles[t][1]],
                  &c = f.points[f.triangles[t][2]];
      const Point lo{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y})};
      const Point hi{std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y})};
      if (!clearly_within(box_segment(lo, hi, p, q), r)) continue;
      INFO("query " << query << ", triangle " << t);
      CHECK(std::binary_search(ts.begin(), ts.end(), t));
    }
    const std::vector<uint32_t> vs = grid.vertices_near(p, q, r);
    for (uint32_t v = 0; v < f.points.size(); ++v)
      if (clearly_within(point_segment(f.points[v], p, q), r)) {
        INFO("query " << query << ", vertex " << v);
        CHECK(std::binary_search(vs.begin(), vs.end(), v));
      }
  }
}
