// domain: the triangles cover exactly the domain of the PSLG: the convex hull of the input
// points minus every hole — the region reachable from a hole seed without crossing a segment —
// and, unless Expect::keep_convex_hull (Triangle's -c) or there are no segments, minus the
// exterior — the region reachable from the outside without crossing a segment (Triangle's
// default, and the CGAL peer's). "Carving" below means that exterior is removed.
//
// valid (step 4b) has shown the covered region is bounded by disjoint simple cycles. Checked:
//  (1) every boundary edge lies on an input segment — is an edge of a constraint chain
//      (constraints.h: exact, or through Steiner points within the stated tolerance where a
//      crossing split the segment; the one test for "on a segment", shared with the flood) —
//      or on the hull boundary when not carving
//      (so nothing sticks out of the hull and every cut follows segments); when carving, the
//      triangles behind a non-segment hull edge are reachable from the outside and reported,
//      with all that is reachable from them without crossing a segment,
//  (2) no hole seed lies in a covered triangle (if one does, every triangle reachable from it
//      without crossing a segment is reported: Triangle's flood). A seed strictly outside the
//      input's hull seeds nothing (the domain lies within the hull), even where a mesh covers
//      it through hull points rounded outward within tolerance (pockets of (3)),
//  (3) every uncovered region holds a seed or is exterior: the region inside each clockwise
//      cycle (innermost containing cycle of the seed) needs a seed; each pocket between the hull
//      and an outer cycle (a maximal run of non-hull boundary edges, closed along the hull)
//      needs one unless carving and part of its hull side is not on a segment (then the outside
//      reaches it).
//  (4) a mesh without triangles, for points that span an area, is the whole hull uncovered:
//      it needs a seed in the hull, or carving with some hull edge not on a segment.
// Together these make the covered region the domain, with one known gap: an uncovered region
// that a segment missing from the mesh (exempt in constraints.h because it lies in a hole)
// splits further is taken as one region, so a seed in one part vouches for all of it.
// A seed exactly on the boundary counts as seeding the uncovered side and floods nothing; so does
// a seed within T of an input segment (the boundary along it is rounded within T), for (2), and
// for (3) it seeds every uncovered region whose boundary passes within T of it, on either side.

#include <algorithm>
#include <cmath>
#include <optional>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/boundary.h"
#include "properties/checkers.h"
#include "properties/constraints.h"
#include "properties/hull.h"
#include "properties/segment_index.h"

namespace circumspect::properties::detail {
namespace {

// Cycles, chains and triangles are in local numbers (context.h); reports map them back.
const std::string kDomain = "domain";

bool carving(const Context& ctx) {
  return !ctx.expect.keep_convex_hull && !ctx.input.segments.empty();
}

// Whether [p, q] lies within one input segment (exact).
bool along_segments(const Context& ctx, const Point& p, const Point& q) {
  const std::size_t n = ctx.input.points.size();
  for (auto [i, j] : ctx.input.segments) {
    if (i >= n || j >= n) continue;
    const Point &a = ctx.at(ctx.points.rep[i]), &b = ctx.at(ctx.points.rep[j]);
    if (on_segment(a, b, p) && on_segment(a, b, q)) return true;
  }
  return false;
}

// Whether the segment [p, q] lies on one hull edge (exact). The hull names mesh vertices.
// hull_pos: per mesh vertex (original number), its index in ctx.hull(), or kNone. A hull vertex
// p starts hull edge pos[p] and ends the one before, so its edges are found at once; only a
// vertex that is no hull vertex (a Steiner point inside a hull edge) is looked up edge by edge.
// (One linear search per boundary edge took 60 s at 10^5 points with 5·10^4 collinear hull points.)
bool on_hull_edge(Context& ctx, const std::vector<uint32_t>& hull_pos, uint32_t pv, const Point& p,
                  const Point& q) {
  const auto& hull = ctx.hull();
  const auto& pts = ctx.mesh.vertices;
  const std::size_t h = hull.size();
  std::optional<uint32_t> e;
  if (hull_pos[pv] != kNone)
    e = hull_pos[pv];
  else
    e = hull_edge_of(pts, hull, p);
  if (!e) return false;
  if (on_segment(pts[hull[*e]], pts[hull[(*e + 1) % h]], q)) return true;
  uint32_t before = (*e + h - 1) % h;  // p may be hull[e], which also ends the previous edge
  return p == pts[hull[*e]] && on_segment(pts[hull[before]], pts[hull[*e]], q);
}

// Every triangle reachable from `stack` without crossing a segment (Triangle's flood), as
// original numbers, sorted.
std::vector<uint32_t> flood(Context& ctx, std::vector<uint32_t> stack) {
  const Topology& topo = *ctx.topology;
  const ConstraintChains& chains = chains_of(ctx);
  std::vector<uint8_t> reached(ctx.ltriangles().size(), 0);
  for (uint32_t t : stack) reached[t] = 1;
  std::vector<uint32_t> found;
  while (!stack.empty()) {
    uint32_t t = stack.back();
    stack.pop_back();
    found.push_back(t);
    for (uint32_t h = 3 * t; h < 3 * t + 3; ++h) {
      uint32_t tw = topo.twin(h);
      if (tw == kNone || chains.contains(topo.origin(h), topo.dest(h))) continue;
      uint32_t u = Topology::triangle_of(tw);
      if (!reached[u]) reached[u] = 1, stack.push_back(u);
    }
  }
  return found;
}

void report_flood(const Context& ctx, std::vector<uint32_t> found, std::string what,
                  Violations& out) {
  std::string reason = what + ": " + std::to_string(found.size()) +
                       " triangles reachable from it without crossing a segment are not in the "
                       "domain";
  found = ctx.tids(std::move(found));
  std::sort(found.begin(), found.end());
  if (found.size() > 10000) found.resize(10000);
  out.add(kDomain, std::move(found), {}, std::move(reason));
}

// (1). Also records, per cycle edge, whether it is on the hull (for the pockets of (3)).
std::vector<std::vector<uint8_t>> check_boundary_edges(Context& ctx, Violations& out) {
  const ConstraintChains& chains = chains_of(ctx);
  const bool carve = carving(ctx);
  std::vector<std::vector<uint8_t>> on_hull(ctx.cycles.size());
  std::vector<uint8_t> exterior(ctx.ltriangles().size(), 0);
  std::vector<uint32_t> hull_pos(ctx.mesh.vertices.size(), kNone);
  for (uint32_t e = 0; e < ctx.hull().size(); ++e) hull_pos[ctx.hull()[e]] = e;
  for (std::size_t c = 0; c < ctx.cycles.size(); ++c) {
    const Cycle& cy = ctx.cycles[c];
    const std::size_t k = cy.vertices.size();
    on_hull[c].assign(k, 0);
    for (std::size_t i = 0; i < k; ++i) {
      uint32_t u = cy.vertices[i], v = cy.vertices[(i + 1) % k];
      const uint32_t t = Topology::triangle_of(cy.halfedges[i]);
      on_hull[c][i] = on_hull_edge(ctx, hull_pos, ctx.vid(u), ctx.lp(u), ctx.lp(v));
      if (chains.contains(u, v) || (on_hull[c][i] && !carve)) continue;
      if (!on_hull[c][i]) {
        out.add(kDomain, {ctx.tid(t)}, ctx.vids({u, v}),
                "boundary " + ctx.ename(u, v) +
                    " is neither on the convex hull nor on an input segment");
      } else if (!exterior[t]) {  // carving: the outside comes in through this hull edge
        auto found = flood(ctx, {t});
        for (uint32_t f : found) exterior[f] = 1;
        report_flood(ctx, std::move(found),
                     "hull " + ctx.ename(u, v) + " is not on a segment, so triangle " +
                         ctx.num(ctx.tid(t)) + " is outside",
                     out);
      }
    }
  }
  return on_hull;
}

// (2): a hole seed inside covered triangles (closed containment) floods from them.
void flood_from_seed(Context& ctx, std::size_t seed, Violations& out) {
  const Point& s = ctx.input.holes[seed];
  const auto& tris = ctx.ltriangles();
  std::vector<uint32_t> start;
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Point &a = ctx.lp(tris[t][0]), &b = ctx.lp(tris[t][1]), &c = ctx.lp(tris[t][2]);
    if (s.x < std::min({a.x, b.x, c.x}) || s.x > std::max({a.x, b.x, c.x}) ||
        s.y < std::min({a.y, b.y, c.y}) || s.y > std::max({a.y, b.y, c.y}))
      continue;
    if (oracle::orient2d(a, b, s) >= 0 && oracle::orient2d(b, c, s) >= 0 &&
        oracle::orient2d(c, a, s) >= 0)
      start.push_back(t);
  }
  if (start.empty()) return;
  std::string what = "hole seed " + ctx.num(seed) + " lies in triangle " +
                     ctx.num(ctx.tid(start[0])) + " (a hole)";
  report_flood(ctx, flood(ctx, std::move(start)), std::move(what), out);
}

// The pocket right of the boundary chain u_s → … → u_e along cycle edges first … last (both
// ends on the hull boundary), closed along the hull counter-clockwise from u_s to u_e: the
// chain reversed, then the hull vertices strictly between.
std::vector<Point> pocket(Context& ctx, const Cycle& cy, std::size_t first, std::size_t last) {
  const auto& hull = ctx.hull();
  const auto& pts = ctx.mesh.vertices;  // the hull's numbering
  const std::size_t k = cy.vertices.size(), h = hull.size();
  const std::size_t m = (last + k - first) % k + 1;  // chain edges
  std::vector<Point> poly;
  for (std::size_t j = m + 1; j-- > 0;) poly.push_back(ctx.lp(cy.vertices[(first + j) % k]));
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

// Whether some edge of the closed polygon from index `from` on (its hull side) is not along an
// input segment, so that the outside reaches the region through it.
bool open_to_outside(const Context& ctx, const std::vector<Point>& poly, std::size_t from) {
  for (std::size_t i = from; i < poly.size(); ++i)
    if (!along_segments(ctx, poly[i], poly[(i + 1) % poly.size()])) return true;
  return false;
}

// Whether s lies within T of an edge of the closed polygon `ring` (exact).
bool near_ring(const std::vector<Point>& ring, const Point& s) {
  for (std::size_t i = 0; i < ring.size(); ++i)
    if (oracle::within_tolerance(ring[i], ring[(i + 1) % ring.size()], s)) return true;
  return false;
}

// The seeds within T of an input segment (near_a_segment): they flood nothing (rule (2)) and
// vouch for every uncovered region whose boundary passes within T of them, on either side of
// it, since that boundary is rounded within T of the segment.
using Fringe = std::vector<Point>;

bool seeded(const Context& ctx, const std::vector<Point>& region, const Fringe& fringe) {
  for (const Point& s : ctx.input.holes) {
    bool on = false;
    if (winding(region, s, on) != 0 || on) return true;
  }
  for (const Point& s : fringe)
    if (near_ring(region, s)) return true;
  return false;
}

// A boundary run no farther than the tolerance from the hull: each edge (run[j], run[j+1]) has
// both ends within T of one edge of `side` (side[i] to side[i+1]). The T-neighbourhood of a
// segment is convex, so the region between the run and the side then lies within T of the hull
// boundary: a refiner's split points on a hull edge, rounded to either side of it, and not a
// region left out (the constraints check admits those points within the same T).
bool within_tolerance_of_hull(const std::vector<Point>& run, const std::vector<Point>& side) {
  for (std::size_t j = 0; j + 1 < run.size(); ++j) {
    bool near = false;
    for (std::size_t i = 0; i + 1 < side.size() && !near; ++i)
      near = oracle::within_tolerance(side[i], side[i + 1], run[j]) &&
             oracle::within_tolerance(side[i], side[i + 1], run[j + 1]);
    if (!near) return false;
  }
  return true;
}

// The pocket polygon of pocket() split into its run (poly[0 … m]) and its hull side (poly[m] …
// back to poly[0]).
bool tolerance_sliver(const std::vector<Point>& poly, std::size_t m) {
  const std::vector<Point> run(poly.begin(), poly.begin() + static_cast<std::ptrdiff_t>(m) + 1);
  std::vector<Point> side(poly.begin() + static_cast<std::ptrdiff_t>(m), poly.end());
  side.push_back(poly[0]);
  return within_tolerance_of_hull(run, side);
}

// Original numbers of the triangles along m cycle edges from `first`.
std::vector<uint32_t> run_triangles(const Context& ctx, const Cycle& cy, std::size_t first,
                                    std::size_t m) {
  std::vector<uint32_t> t;
  for (std::size_t j = 0; j < m; ++j)
    t.push_back(ctx.tid(Topology::triangle_of(cy.halfedges[(first + j) % cy.vertices.size()])));
  return t;
}

// A counter-clockwise cycle that touches the hull nowhere: the region between is exterior if
// carving and some hull edge is not on a segment; otherwise it needs a seed outside the cycle.
void check_floating(Context& ctx, const Cycle& cy, const Fringe& fringe, Violations& out,
                    std::size_t& slivers) {
  std::vector<Point> hull_poly;
  for (uint32_t v : ctx.hull()) hull_poly.push_back(ctx.at(v));
  if (carving(ctx) && open_to_outside(ctx, hull_poly, 0)) return;
  // Within tolerance of the hull all round (every hull edge split at points rounded outward or
  // inward): a sliver, not a region left out.
  std::vector<Point> ring, closed = hull_poly;
  for (std::size_t j = 0; j <= cy.vertices.size(); ++j)
    ring.push_back(ctx.lp(cy.vertices[j % cy.vertices.size()]));
  if (!hull_poly.empty()) closed.push_back(hull_poly.front());
  if (closed.size() > 2 && within_tolerance_of_hull(ring, closed)) {
    ++slivers;
    return;
  }
  for (const Point& s : ctx.input.holes) {
    bool on_c = false, on_h = false;
    int wc = winding(ctx.lpoints(), cy, s, on_c);
    int wh = winding(hull_poly, s, on_h);
    // On the cycle counts too: a seed exactly on the boundary seeds the uncovered side, here
    // the outside of this counter-clockwise cycle (a seed at a vertex where it touches the hull).
    if ((on_c || wc == 0) && (wh != 0 || on_h)) return;
  }
  ring.pop_back();  // closed above for the tolerance test
  for (const Point& s : fringe)
    if (near_ring(ring, s)) return;
  out.add(kDomain, run_triangles(ctx, cy, 0, cy.vertices.size()), ctx.vids(cy.vertices),
          "gap: the region between the hull and the boundary cycle through vertex " +
              ctx.vname(cy.vertices[0]) + " holds no hole seed");
}

// (3), pockets: each maximal run of non-hull edges of a counter-clockwise cycle.
void check_pockets(Context& ctx, const std::vector<std::vector<uint8_t>>& on_hull,
                   const std::vector<int>& orientation, const Fringe& fringe, Violations& out) {
  std::size_t slivers = 0;
  for (std::size_t c = 0; c < ctx.cycles.size(); ++c) {
    const Cycle& cy = ctx.cycles[c];
    const std::size_t k = cy.vertices.size();
    if (orientation[c] <= 0) continue;
    if (std::none_of(on_hull[c].begin(), on_hull[c].end(), [](uint8_t b) { return b; })) {
      check_floating(ctx, cy, fringe, out, slivers);
      continue;
    }
    for (std::size_t first = 0; first < k; ++first) {
      if (on_hull[c][first] || !on_hull[c][(first + k - 1) % k]) continue;
      std::size_t last = first;
      while (!on_hull[c][(last + 1) % k]) last = (last + 1) % k;
      std::size_t m = (last + k - first) % k + 1;
      std::vector<Point> poly = pocket(ctx, cy, first, last);
      if (carving(ctx) && open_to_outside(ctx, poly, m)) continue;
      if (seeded(ctx, poly, fringe)) continue;
      if (tolerance_sliver(poly, m)) {
        ++slivers;
        continue;
      }
      std::vector<uint32_t> verts;
      for (std::size_t j = 0; j <= m; ++j) verts.push_back(ctx.vid(cy.vertices[(first + j) % k]));
      out.add(kDomain, run_triangles(ctx, cy, first, m), verts,
              "gap: the pocket between the hull and the boundary from vertex " +
                  ctx.num(verts.front()) + " to " + ctx.num(verts.back()) +
                  " holds no hole seed");
    }
  }
  if (slivers)
    ctx.notes.push_back("domain: " + std::to_string(slivers) +
                        " pockets between the hull and the boundary lie within tolerance of the "
                        "hull (rounded points on hull edges; " + std::string(oracle::kToleranceText) +
                        ")");
}

// (3), holes: the region inside each clockwise cycle must be the innermost cycle around a seed.
void check_holes(Context& ctx, const std::vector<int>& orientation, const Fringe& fringe,
                 Violations& out) {
  const auto& pts = ctx.lpoints();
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
  for (std::size_t j = 0; j < m && !fringe.empty(); ++j) {
    std::vector<Point> ring;
    for (uint32_t v : ctx.cycles[j].vertices) ring.push_back(pts[v]);
    for (const Point& s : fringe)
      if (near_ring(ring, s)) has_seed[j] = 1;
  }
  for (std::size_t j = 0; j < m; ++j)
    if (orientation[j] < 0 && !has_seed[j]) {
      const Cycle& cy = ctx.cycles[j];
      out.add(kDomain, run_triangles(ctx, cy, 0, cy.vertices.size()), ctx.vids(cy.vertices),
              "gap: the hole bounded by the cycle through vertex " + ctx.vname(cy.vertices[0]) +
                  " holds no hole seed");
    }
}

// Whether s lies within T of an input segment (oracle::within_tolerance): the mesh's boundary
// along a segment is a chain of points rounded within T of it, so such a seed lies on neither
// side of it at the scale the checks resolve, as a seed exactly on the boundary.
// (The index leaves out segments with an index out of range.)
bool near_a_segment(const SegmentIndex& index, const Point& s) {
  return !index.within(s).empty();
}

bool on_any_cycle(const Context& ctx, const Point& s) {
  for (const Cycle& cy : ctx.cycles) {
    bool on = false;
    winding(ctx.lpoints(), cy, s, on);
    if (on) return true;
  }
  return false;
}

}  // namespace

// No triangles at all although the distinct points span an area: the whole hull is uncovered,
// which only the outside (carving, with a hull edge off the segments) or a seed can explain.
void check_empty(Context& ctx, Violations& out) {
  std::vector<Point> hull_poly;
  for (uint32_t v : ctx.hull()) hull_poly.push_back(ctx.at(v));
  if (carving(ctx) && open_to_outside(ctx, hull_poly, 0)) return;
  if (seeded(ctx, hull_poly, {})) return;
  out.add(kDomain, {}, ctx.hull(),
          "gap: the mesh has no triangles, but the convex hull of the input holds no hole seed" +
              std::string(carving(ctx) ? " and its boundary is all on segments"
                                       : " (and the exterior is kept: no segments or "
                                         "--convex-hull)"));
}

void check_domain(Context& ctx, Violations& out) {
  if (ctx.mesh.vertices.size() < ctx.input.points.size()) return;
  if (ctx.ltriangles().empty()) {
    if (ctx.points.expects_triangles()) check_empty(ctx, out);
    return;
  }
  auto on_hull = check_boundary_edges(ctx, out);
  std::optional<SegmentIndex> segments;
  Fringe fringe;
  for (std::size_t s = 0; s < ctx.input.holes.size(); ++s) {
    const Point& seed = ctx.input.holes[s];
    if (!std::isfinite(seed.x) || !std::isfinite(seed.y) || on_any_cycle(ctx, seed) ||
        outside_hull(ctx.mesh.vertices, ctx.hull(), seed))
      continue;
    if (!segments) segments.emplace(ctx.input, ctx.points.rep);
    if (near_a_segment(*segments, seed)) {
      fringe.push_back(seed);
      continue;
    }
    flood_from_seed(ctx, s, out);
  }
  std::vector<int> orientation;
  for (const Cycle& cy : ctx.cycles) orientation.push_back(simple_orientation(ctx.lpoints(), cy));
  check_holes(ctx, orientation, fringe, out);
  check_pockets(ctx, on_hull, orientation, fringe, out);
}

}  // namespace circumspect::properties::detail
