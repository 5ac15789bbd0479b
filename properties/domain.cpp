// domain: the triangles cover exactly the domain of the PSLG. Convention (Triangle's -c, CGAL's
// constrained triangulation with marked domains): the domain is the convex hull of the input
// points minus every hole — a region bounded by segments (and the hull) that holds a hole seed.
// Triangle without -c also eats concavities inward from the hull; that is not modelled.
//
// valid (step 4b) has shown the covered region is bounded by disjoint simple cycles. Checked:
//  (1) every boundary edge lies on the hull boundary or on an input segment (so nothing sticks
//      out of the hull and every cut follows segments),
//  (2) no hole seed lies in a covered triangle (if one does, every triangle reachable from it
//      without crossing a segment is reported: Triangle's flood),
//  (3) every uncovered region holds a seed: the region inside each clockwise cycle (innermost
//      containing cycle of the seed), and each pocket between the hull and an outer cycle
//      (the polygon of a maximal run of non-hull boundary edges closed along the hull).
// Together these make the covered region the domain, with one known gap: an uncovered region
// that a segment missing from the mesh (exempt in constraints.h because it lies in a hole)
// splits further is taken as one region, so a seed in one part vouches for all of it.
// A seed exactly on the boundary counts as seeding the uncovered side and floods nothing.

#include <algorithm>
#include <cmath>

#include "oracle/exact.h"
#include "properties/boundary.h"
#include "properties/checkers.h"
#include "properties/constraints.h"
#include "properties/hull.h"

namespace circumspect::properties::detail {
namespace {

const std::string kDomain = "domain";

bool edge_on_hull(Context& ctx, uint32_t u, uint32_t v) {
  const auto& hull = ctx.hull();
  const auto& pts = ctx.mesh.vertices;
  const std::size_t h = hull.size();
  auto e = hull_edge_of(pts, hull, pts[u]);
  if (!e) return false;
  if (on_segment(pts[hull[*e]], pts[hull[(*e + 1) % h]], pts[v])) return true;
  uint32_t before = (*e + h - 1) % h;  // u may be hull[e], which also ends the previous edge
  return pts[u] == pts[hull[*e]] && on_segment(pts[hull[before]], pts[hull[*e]], pts[v]);
}

// (1). Also records, per cycle edge, whether it is on the hull (for the pockets of (3)).
std::vector<std::vector<uint8_t>> check_boundary_edges(Context& ctx, Violations& out) {
  const ConstraintChains& chains = chains_of(ctx);
  std::vector<std::vector<uint8_t>> on_hull(ctx.cycles.size());
  for (std::size_t c = 0; c < ctx.cycles.size(); ++c) {
    const Cycle& cy = ctx.cycles[c];
    const std::size_t k = cy.vertices.size();
    on_hull[c].assign(k, 0);
    for (std::size_t i = 0; i < k; ++i) {
      uint32_t u = cy.vertices[i], v = cy.vertices[(i + 1) % k];
      on_hull[c][i] = edge_on_hull(ctx, u, v);
      if (!on_hull[c][i] && !chains.contains(u, v))
        out.add(kDomain, {Topology::triangle_of(cy.halfedges[i])}, {u, v},
                "boundary " + edge_text(u, v) +
                    " is neither on the convex hull nor on an input segment");
    }
  }
  return on_hull;
}

// (2): Triangle's flood from the seed's triangle across non-segment edges.
void flood_from_seed(Context& ctx, std::size_t seed, Violations& out) {
  const Point& s = ctx.input.holes[seed];
  const Topology& topo = *ctx.topology;
  const ConstraintChains& chains = chains_of(ctx);
  const auto& tris = ctx.mesh.triangles;
  std::vector<uint8_t> in_hole(tris.size(), 0);
  std::vector<uint32_t> stack, found;
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Point &a = ctx.at(tris[t][0]), &b = ctx.at(tris[t][1]), &c = ctx.at(tris[t][2]);
    if (s.x < std::min({a.x, b.x, c.x}) || s.x > std::max({a.x, b.x, c.x}) ||
        s.y < std::min({a.y, b.y, c.y}) || s.y > std::max({a.y, b.y, c.y}))
      continue;
    if (oracle::orient2d(a, b, s) >= 0 && oracle::orient2d(b, c, s) >= 0 &&
        oracle::orient2d(c, a, s) >= 0)
      stack.push_back(t), in_hole[t] = 1;
  }
  while (!stack.empty()) {
    uint32_t t = stack.back();
    stack.pop_back();
    found.push_back(t);
    for (uint32_t h = 3 * t; h < 3 * t + 3; ++h) {
      uint32_t tw = topo.twin(h);
      if (tw == kNone || chains.contains(topo.origin(h), topo.dest(h))) continue;
      uint32_t u = Topology::triangle_of(tw);
      if (!in_hole[u]) in_hole[u] = 1, stack.push_back(u);
    }
  }
  if (found.empty()) return;
  std::sort(found.begin(), found.end());
  std::string reason = "hole seed " + std::to_string(seed) + " lies in triangle " +
                       std::to_string(found[0]) + ": " + std::to_string(found.size()) +
                       " triangles reachable from it without crossing a segment are in a hole";
  if (found.size() > 10000) found.resize(10000);
  out.add(kDomain, std::move(found), {}, std::move(reason));
}

// The pocket right of the boundary chain u_s → … → u_e along cycle edges first … last (both
// ends on the hull boundary), closed along the hull counter-clockwise from u_s to u_e: the
// chain reversed, then the hull vertices strictly between.
std::vector<Point> pocket(Context& ctx, const Cycle& cy, std::size_t first, std::size_t last) {
  const auto& hull = ctx.hull();
  const auto& pts = ctx.mesh.vertices;
  const std::size_t k = cy.vertices.size(), h = hull.size();
  const std::size_t m = (last + k - first) % k + 1;  // chain edges
  std::vector<Point> poly;
  for (std::size_t j = m + 1; j-- > 0;) poly.push_back(pts[cy.vertices[(first + j) % k]]);
  const Point us = poly.back(), ue = poly.front();
  uint32_t es = *hull_edge_of(pts, hull, us), ee = *hull_edge_of(pts, hull, ue);
  std::size_t count = (ee + h - es) % h;
  if (count == 0) {  // one hull edge: nothing between, unless u_e comes before u_s on it
    Along along(pts[hull[es]], pts[hull[(es + 1) % h]]);
    count = along.before(us, ue) ? 0 : h;
  }
  for (std::size_t j = 1; j <= count; ++j) {
    const Point& p = pts[hull[(es + j) % h]];
    if (!(p == ue)) poly.push_back(p);
  }
  return poly;
}

bool seeded(const Context& ctx, const std::vector<Point>& region) {
  for (const Point& s : ctx.input.holes) {
    bool on = false;
    if (winding(region, s, on) != 0 || on) return true;
  }
  return false;
}

std::vector<uint32_t> run_triangles(const Cycle& cy, std::size_t first, std::size_t m) {
  std::vector<uint32_t> t;
  for (std::size_t j = 0; j < m; ++j)
    t.push_back(Topology::triangle_of(cy.halfedges[(first + j) % cy.vertices.size()]));
  return t;
}

// (3), pockets: each maximal run of non-hull edges of a counter-clockwise cycle.
void check_pockets(Context& ctx, const std::vector<std::vector<uint8_t>>& on_hull,
                   const std::vector<int>& orientation, Violations& out) {
  for (std::size_t c = 0; c < ctx.cycles.size(); ++c) {
    const Cycle& cy = ctx.cycles[c];
    const std::size_t k = cy.vertices.size();
    if (orientation[c] <= 0) continue;
    if (std::none_of(on_hull[c].begin(), on_hull[c].end(), [](uint8_t b) { return b; })) {
      // Touches the hull nowhere: the region between needs a seed outside this cycle.
      std::vector<Point> hull_poly;
      for (uint32_t v : ctx.hull()) hull_poly.push_back(ctx.at(v));
      bool found = false;
      for (const Point& s : ctx.input.holes) {
        bool on_c = false, on_h = false;
        int wc = winding(ctx.mesh.vertices, cy, s, on_c);
        int wh = winding(hull_poly, s, on_h);
        found = found || (!on_c && wc == 0 && (wh != 0 || on_h));
      }
      if (!found)
        out.add(kDomain, run_triangles(cy, 0, k), cy.vertices,
                "gap: the region between the hull and the boundary cycle through vertex " +
                    std::to_string(cy.vertices[0]) + " holds no hole seed");
      continue;
    }
    for (std::size_t first = 0; first < k; ++first) {
      if (on_hull[c][first] || !on_hull[c][(first + k - 1) % k]) continue;
      std::size_t last = first;
      while (!on_hull[c][(last + 1) % k]) last = (last + 1) % k;
      std::size_t m = (last + k - first) % k + 1;
      if (seeded(ctx, pocket(ctx, cy, first, last))) continue;
      std::vector<uint32_t> verts;
      for (std::size_t j = 0; j <= m; ++j) verts.push_back(cy.vertices[(first + j) % k]);
      out.add(kDomain, run_triangles(cy, first, m), verts,
              "gap: the pocket between the hull and the boundary from vertex " +
                  std::to_string(verts.front()) + " to " + std::to_string(verts.back()) +
                  " holds no hole seed");
    }
  }
}

// (3), holes: the region inside each clockwise cycle must be the innermost cycle around a seed.
void check_holes(Context& ctx, const std::vector<int>& orientation, Violations& out) {
  const auto& pts = ctx.mesh.vertices;
  const std::size_t m = ctx.cycles.size();
  std::vector<int> depth(m, 0);
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t i = 0; i < m; ++i) {
      bool on = false;
      if (i != j) depth[j] += winding(pts, ctx.cycles[i], pts[ctx.cycles[j].vertices[0]], on) != 0;
    }
  std::vector<uint8_t> has_seed(m, 0);
  for (const Point& s : ctx.input.holes) {
    std::size_t innermost = SIZE_MAX;
    for (std::size_t j = 0; j < m; ++j) {
      bool on = false;
      int w = winding(pts, ctx.cycles[j], s, on);
      if (on) {
        innermost = j;
        break;
      }
      if (w != 0 && (innermost == SIZE_MAX || depth[j] > depth[innermost])) innermost = j;
    }
    if (innermost != SIZE_MAX) has_seed[innermost] = 1;
  }
  for (std::size_t j = 0; j < m; ++j)
    if (orientation[j] < 0 && !has_seed[j]) {
      const Cycle& cy = ctx.cycles[j];
      out.add(kDomain, run_triangles(cy, 0, cy.vertices.size()), cy.vertices,
              "gap: the hole bounded by the cycle through vertex " +
                  std::to_string(cy.vertices[0]) + " holds no hole seed");
    }
}

bool on_any_cycle(const Context& ctx, const Point& s) {
  for (const Cycle& cy : ctx.cycles) {
    bool on = false;
    winding(ctx.mesh.vertices, cy, s, on);
    if (on) return true;
  }
  return false;
}

}  // namespace

void check_domain(Context& ctx, Violations& out) {
  if (ctx.mesh.triangles.empty() || ctx.mesh.vertices.size() < ctx.input.points.size()) return;
  auto on_hull = check_boundary_edges(ctx, out);
  for (std::size_t s = 0; s < ctx.input.holes.size(); ++s) {
    const Point& seed = ctx.input.holes[s];
    if (!std::isfinite(seed.x) || !std::isfinite(seed.y) || on_any_cycle(ctx, seed)) continue;
    flood_from_seed(ctx, s, out);
  }
  std::vector<int> orientation;
  for (const Cycle& cy : ctx.cycles)
    orientation.push_back(simple_orientation(ctx.mesh.vertices, cy));
  check_holes(ctx, orientation, out);
  check_pockets(ctx, on_hull, orientation, out);
}

}  // namespace circumspect::properties::detail
