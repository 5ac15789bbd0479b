// hull: the mesh boundary is the convex hull of the distinct input points, with every input
// point on a hull edge a boundary vertex (the exact hull of input_points.h, computed from the
// input alone). Together with valid (which makes the boundary a convex cycle enclosing exactly
// the triangles) this is "the triangles cover exactly the convex hull". Where Steiner points
// are allowed, they may subdivide hull edges (exactly collinear, strictly inside the edge).

#include "properties/hull.h"

#include <algorithm>

#include "oracle/exact.h"
#include "properties/checkers.h"

namespace circumspect::properties::detail {

bool on_segment(const Point& a, const Point& b, const Point& p) {
  return oracle::orient2d(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

std::optional<uint32_t> hull_edge_of(const std::vector<Point>& pts,
                                     const std::vector<uint32_t>& hull, const Point& p) {
  const std::size_t h = hull.size();
  for (uint32_t e = 0; e < h; ++e) {
    const Point& a = pts[hull[e]];
    const Point& b = pts[hull[(e + 1) % h]];
    if (!(p == b) && on_segment(a, b, p)) return e;
  }
  return std::nullopt;
}

bool outside_hull(const std::vector<Point>& pts, const std::vector<uint32_t>& hull,
                  const Point& p) {
  const std::size_t h = hull.size();
  if (h < 3) return true;
  for (uint32_t e = 0; e < h; ++e)
    if (oracle::orient2d(pts[hull[e]], pts[hull[(e + 1) % h]], p) < 0) return true;
  return false;
}

namespace {

const std::string kHull = "hull";

// The outer boundary cycle in original numbers: vertex i and the triangle on edge i.
struct Boundary {
  std::vector<uint32_t> vertices, triangles;
};

// Walks the boundary from hull[0]: every boundary vertex is the next hull vertex or, where
// allowed, a Steiner point inside the current hull edge; the walk must end where it began.
void check_order(Context& ctx, const Boundary& cycle, std::size_t start, Violations& out) {
  const auto& hull = ctx.hull();
  const std::size_t k = cycle.vertices.size(), h = hull.size(), n = ctx.input.points.size();
  std::size_t next = 1;  // index into hull of the vertex expected next
  for (std::size_t s = 1; s <= k; ++s) {
    uint32_t b = cycle.vertices[(start + s) % k];
    if (b == hull[next % h]) {
      ++next;
      continue;
    }
    const Point& a = ctx.at(hull[(next - 1) % h]);
    const Point& c = ctx.at(hull[next % h]);
    bool steiner_on_edge = ctx.steiner_allowed && b >= n && on_segment(a, c, ctx.at(b)) &&
                           !(ctx.at(b) == a) && !(ctx.at(b) == c);
    if (!steiner_on_edge) {
      out.add(kHull, {cycle.triangles[(start + s) % k]}, {b, hull[next % h]},
              "boundary vertex " + ctx.num(b) + " comes where hull vertex " +
                  ctx.num(hull[next % h]) + " should");
      return;
    }
  }
  if (next != h + 1)
    out.add(kHull, {}, {}, "the boundary does not go around the hull exactly once");
}

}  // namespace

void check_hull(Context& ctx, Violations& out) {
  if (!ctx.points.expects_triangles()) return;  // no hull polygon; `vertices` judges triangles
  const auto& hull = ctx.hull();
  const std::size_t V = ctx.mesh.vertices.size(), n = ctx.input.points.size();
  if (V < n) return;  // `vertices` reports it; hull indices would not name mesh vertices
  if (ctx.outer == SIZE_MAX) {
    out.add(kHull, {}, {hull[0]},
            "the mesh has no boundary; the hull has " + std::to_string(hull.size()) + " vertices");
    return;
  }
  Boundary cycle{ctx.vids(ctx.cycles[ctx.outer].vertices), {}};
  for (uint32_t e : ctx.cycles[ctx.outer].halfedges)
    cycle.triangles.push_back(ctx.tid(Topology::triangle_of(e)));
  std::vector<uint8_t> on_boundary(V, 0), on_hull(V, 0);
  for (uint32_t v : cycle.vertices) on_boundary[v] = 1;
  bool missing = false;
  for (uint32_t v : hull) {
    on_hull[v] = 1;
    if (!on_boundary[v]) {
      out.add(kHull, {}, {v}, "hull vertex " + ctx.num(v) + " is not on the mesh boundary");
      missing = true;
    }
  }
  for (std::size_t s = 0; s < cycle.vertices.size(); ++s) {
    uint32_t v = cycle.vertices[s];
    if (!on_hull[v] && !(ctx.steiner_allowed && v >= n)) {
      out.add(kHull, {cycle.triangles[s]}, {v},
              "boundary vertex " + ctx.num(v) + " is not on the convex hull");
      missing = true;
    }
  }
  if (missing) return;
  std::size_t start =
      std::find(cycle.vertices.begin(), cycle.vertices.end(), hull[0]) - cycle.vertices.begin();
  check_order(ctx, cycle, start, out);
}

}  // namespace circumspect::properties::detail
