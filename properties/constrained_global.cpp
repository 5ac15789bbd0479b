// constrained-delaunay, global witness: brute force over every (triangle, vertex) pair, as
// delaunay_global, but a vertex strictly inside a triangle's circumcircle is a violation only
// when it is VISIBLE from the triangle's interior (Chew; Shewchuk: a triangle is constrained
// Delaunay iff its open circumdisk holds no vertex visible from its interior). Blocking edges
// are the constraint chains (constraints.h), the same edges the local test exempts.
//
// Visibility. v is visible from triangle t when some x in the open triangle has [x, v] meeting
// no blocking edge except at v. (Grazing an edge's endpoint blocks; as the set of such x is
// open, this differs from "crossing no edge's relative interior" only in degenerate cases.)
//
// WHY THE TEST BELOW DECIDES IT EXACTLY, for an embedded mesh (valid's level embedded: open
// triangles pairwise disjoint, edges meeting only at shared endpoints). Let D be t's open
// circumdisk and v in D, not a corner of t.
//  (1) D minus the closed triangle is three disjoint open caps, one beyond each edge's line (a
//      point beyond two edge lines lies in the vertical angle at their common corner, outside
//      the disk). If v lies in the closed triangle (only in an invalid mesh) it is visible.
//  (2) Otherwise v is in the cap beyond one edge e = [p, q]. For x in the open triangle, [x, v]
//      lies in D (convex) and crosses e's line inside D, i.e. on the chord e, and not at p or q
//      (the line through an inner point x and the circle point p leaves the closed disk at p).
//      So every such segment crosses e's relative interior at a point y, with [x, y) inside the
//      open triangle, where no edge passes. Hence: if e is a blocking edge, v is hidden; else v is
//      visible iff some y in e's relative interior has [v, y] meeting no blocking edge but at v.
//  (3) The directions from v to e's relative interior form the open angle q v p (< π). Split it
//      at the directions of every blocking edge's endpoints that lie strictly inside it. Within
//      one open sector the answer is constant: a ray from v in the sector meets a blocking edge
//      s before e's line exactly for the directions between s's endpoints (clipped where s
//      crosses e's line, which in an embedded mesh happens outside [p, q], hence outside the
//      angle; s cannot cross e's interior). And the set of good y is open in e, so if it is
//      nonempty it holds a direction inside some open sector. So v is visible iff, for some
//      sector, the ray along (w1 - v) + (w2 - v) — w1, w2 its bounding points, strictly inside —
//      meets no blocking edge before or on e's line (oracle::ray_meets_segment, exact).
// Only blocking edges whose bounding box meets that of the triangle (v, p, q) can meet such a
// ray (the ray up to e's line lies in that triangle), so only those are tested.
//
// In a triangulation whose boundary edges are all blocking or on the convex hull, this agrees
// with the local test (every non-blocking interior edge locally Delaunay): the classic walk
// from x to v across non-blocking edges makes the circumdisks grow on the far side of each.

#include <algorithm>
#include <cmath>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/checkers.h"
#include "properties/constraints.h"

namespace circumspect::properties::detail {
namespace {

const std::string kProperty = "constrained-delaunay";

struct Obstacle {
  Point a, b, lo, hi;
};

bool boxes_meet(const Point& lo1, const Point& hi1, const Point& lo2, const Point& hi2) {
  return lo1.x <= hi2.x && lo2.x <= hi1.x && lo1.y <= hi2.y && lo2.y <= hi1.y;
}

// (2) and (3) above for v in the cap beyond the edge p → q of a counter-clockwise triangle.
bool visible_across(const Point& v, const Point& p, const Point& q,
                    const std::vector<Obstacle>& obstacles) {
  const Point lo{std::min({v.x, p.x, q.x}), std::min({v.y, p.y, q.y})};
  const Point hi{std::max({v.x, p.x, q.x}), std::max({v.y, p.y, q.y})};
  std::vector<const Obstacle*> near;
  for (const Obstacle& o : obstacles)
    if (boxes_meet(lo, hi, o.lo, o.hi)) near.push_back(&o);
  if (near.empty()) return true;
  // v is right of p → q, so the angle runs counter-clockwise from q to p.
  std::vector<Point> inside;
  for (const Obstacle* o : near)
    for (const Point& w : {o->a, o->b})
      if (oracle::orient2d(v, q, w) > 0 && oracle::orient2d(v, w, p) > 0) inside.push_back(w);
  // Within an angle below π, counter-clockwise order of directions is orient2d's sign.
  std::sort(inside.begin(), inside.end(),
            [&](const Point& a, const Point& b) { return oracle::orient2d(v, a, b) > 0; });
  std::vector<Point> bounds = {q};
  for (const Point& w : inside)
    if (oracle::orient2d(v, bounds.back(), w) != 0) bounds.push_back(w);
  bounds.push_back(p);
  for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
    bool blocked = false;
    for (const Obstacle* o : near)
      if (oracle::ray_meets_segment(v, bounds[k], bounds[k + 1], o->a, o->b, p, q)) {
        blocked = true;
        break;
      }
    if (!blocked) return true;
  }
  return false;
}

}  // namespace

void check_constrained_global(Context& ctx, Violations& out) {
  const ConstraintChains& chains = chains_of(ctx);
  std::vector<Obstacle> obstacles;
  for (uint64_t key : chains.edges) {
    const Point &a = ctx.lp(uint32_t(key >> 32)), &b = ctx.lp(uint32_t(key));
    obstacles.push_back({a, b, {std::min(a.x, b.x), std::min(a.y, b.y)},
                         {std::max(a.x, b.x), std::max(a.y, b.y)}});
  }
  // Witnesses as delaunay_global's: every input point, and every mesh vertex not at its input
  // point (Steiner points, used or not: one in a hole must be hidden).
  const auto& pts = ctx.mesh.vertices;
  const std::size_t n = ctx.input.points.size();
  std::vector<Point> witnesses;
  std::vector<uint32_t> witness_index;
  for (uint32_t i = 0; i < n; ++i)
    if (ctx.points.rep[i] == i) witnesses.push_back(ctx.input.points[i]), witness_index.push_back(i);
  for (uint32_t v = 0; v < pts.size(); ++v)
    if ((v >= n || !(pts[v] == ctx.input.points[v])) && (ctx.used[v] || v >= n) &&
        std::isfinite(pts[v].x) && std::isfinite(pts[v].y))
      witnesses.push_back(pts[v]), witness_index.push_back(v);
  const auto& tris = ctx.ltriangles();
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Point* c[3] = {&ctx.lp(tris[t][0]), &ctx.lp(tris[t][1]), &ctx.lp(tris[t][2])};
    for (std::size_t w = 0; w < witnesses.size(); ++w) {
      const Point& v = witnesses[w];
      if (oracle::incircle(*c[0], *c[1], *c[2], v) <= 0) continue;
      int beyond = -1;
      for (int k = 0; k < 3; ++k)
        if (oracle::orient2d(*c[k], *c[(k + 1) % 3], v) < 0) beyond = k;
      if (beyond >= 0) {
        const uint32_t lp = tris[t][beyond], lq = tris[t][(beyond + 1) % 3];
        if (chains.contains(lp, lq) || !visible_across(v, ctx.lp(lp), ctx.lp(lq), obstacles))
          continue;
      }
      const uint32_t tt = ctx.tid(t);
      std::vector<uint32_t> vs = ctx.vids({tris[t][0], tris[t][1], tris[t][2]});
      vs.push_back(witness_index[w]);
      out.add(kProperty, {tt}, std::move(vs),
              "vertex " + ctx.num(witness_index[w]) + " is strictly inside the circumcircle of " +
                  ctx.tri(tt) + " and visible from its interior (global witness)");
    }
  }
}

}  // namespace circumspect::properties::detail

namespace circumspect::properties {

std::vector<Violation> constrained_delaunay_global(const Input& input, const Mesh& mesh,
                                                   unsigned index_base) {
  Expect expect{Expectation::cdt, 0, 0};
  expect.index_base = index_base;
  detail::Context ctx(input, mesh, expect);
  if (!ctx.points.finite)
    return {{std::string(detail::kProperty), {}, {}, "the input has a non-finite coordinate (an input error)"}};
  detail::Violations scratch;
  detail::check_valid(ctx, scratch);
  if (ctx.level < detail::Level::embedded)
    return {{std::string(detail::kProperty), {}, {},
             "the global witness needs a valid mesh (an embedding without overlap); see valid"}};
  detail::Violations out;
  detail::check_constrained_global(ctx, out);
  return out.take();
}

}  // namespace circumspect::properties
