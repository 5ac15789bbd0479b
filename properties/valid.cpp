// valid: the triangles are an embedding — no overlap, no gap — of a convex polygon (point sets)
// or of a polygonal region with holes (PSLGs), established from exact local checks and one
// exact global check of the boundary.
//
// WHY THE CHECKS BELOW IMPLY "NO OVERLAP, NO GAP". For a point p on no edge, let D(p) be the
// number of triangles whose interior contains p.
//  (1) A strictly counter-clockwise triangle t (orient2d > 0, exact) has winding number
//      wind(∂t, p) = 1 for p inside t and 0 outside. Winding numbers add over 1-chains, so
//      D(p) = Σ_t wind(∂t, p) = wind(Σ_t ∂t, p).
//  (2) In the chain Σ_t ∂t a directed edge a→b cancels its reverse b→a. When no directed edge
//      occurs twice (checked; it also bounds every edge to two triangles), the chain is exactly
//      the set of half-edges without a twin: the boundary half-edges.
//  (3) When every vertex link is a single fan (checked), each boundary vertex has exactly one
//      boundary half-edge in and one out, so the boundary half-edges form vertex-disjoint closed
//      cycles C_1 … C_m, and D(p) = Σ_i wind(C_i, p).
//  (4a) Point sets: m must be 1 and C_1 must turn left or straight (never back) at each vertex
//      and through exactly one revolution (checked exactly, boundary.h convex_once): C_1 is the
//      boundary of a convex polygon P traversed counter-clockwise, so D = 1 inside P, 0 outside.
//  (4b) PSLGs: the cycles must be simple and pairwise disjoint (checked: no two boundary edges
//      meet except consecutive ones at their shared vertex). By Jordan, wind(C_i, ·) is ±1 inside
//      C_i (its orientation) and 0 outside, so D is constant on each face of the arrangement of
//      the cycles; just left of C_i (where its triangles are) D = L_i and just right D = L_i − 1,
//      with L_i = [C_i counter-clockwise] + Σ_{j≠i} wind(C_j, v) for any vertex v of C_i. Every
//      face borders some cycle, so D ∈ {0, 1} everywhere iff L_i = 1 for all i (checked exactly).
// SPLIT VERTICES (PSLGs). A carved domain's kept regions may touch at one vertex v (two squares
// sharing a corner; the opposite cells at a crossing), so v's triangles form several open fans.
// Checked instead of (3) there: the fans' angular sectors are pairwise disjoint, meeting only at
// v (valid_structure.cpp, exact orient2d). Each fan then gets its own copy of v (local_mesh.h)
// and the cycles are traced per copy: every copy has one boundary half-edge in and one out, so
// (3) holds for the copies, and a cycle enters and leaves a copy through its own fan's two
// boundary rays. The cycles are then simple and disjoint but for touching at such vertices
// (first_contact allows two edges that end at one split vertex, unless they run along one ray).
// (4b) stays sound: pull each copy a distance δ into its fan's sector along its bisector. The
// sectors are disjoint, so the pulled cycles are simple and pairwise disjoint, and (4b) applies
// to them. A cycle changes only along the two thin triangles between its old and new corner, so
// for any p off the edges and δ small enough every winding number at p is unchanged: D(p) is
// the same for the pulled cycles. A shared point is measure zero; what matters is that the fans
// do not overlap each other, which the sector check establishes. L_i is evaluated at a point
// just left of C_i's first edge next to its first vertex, symbolically (boundary.h
// winding_beside: inside the triangle on that edge, on no line through two vertices), summing
// wind(C_j, ·) over all cycles, C_i included: the same L_i as [C_i ccw] + Σ_{j≠i} wind(C_j, v)
// but defined even when every vertex of C_i is shared with another cycle.
// Euler (euler.cpp) counts the split mesh: V is the number of vertex copies, one per fan, so a
// component is a surface whose boundary cycles are the traced ones, χ = 2 − B as before.
// Hence D ≤ 1 off the edges: the open triangles are pairwise disjoint (two open sets that meet,
// meet in an open set, which holds points off every edge) — no overlap; and the closed triangles
// cover exactly the closure of {D = 1}, i.e. P (4a) or the region the cycles bound (4b) — no gap
// in it. No Euler-characteristic or disc argument is needed. What valid leaves to other
// properties: that P is the input's convex hull (`hull`: its vertex cycle is the exact hull),
// and that the region of (4b) is the domain (`domain`). The local checks also name culprits
// the argument would only show exist (a bow-tie vertex, a repeated triangle).

#include <algorithm>
#include <cmath>

#include "oracle/exact.h"
#include "properties/boundary.h"
#include "properties/checkers.h"
#include "properties/input_points.h"

namespace circumspect::properties::detail {
namespace {

const std::string kValid = "valid";

// Layer 1. True when every triangle can be used as three in-range, distinct, finite vertices.
bool check_indices(Context& ctx, Violations& out) {
  const auto& tris = ctx.mesh.triangles;
  const std::size_t V = ctx.mesh.vertices.size();
  ctx.used.assign(V, 0);
  bool ok = true;
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Triangle& tri = tris[t];
    bool in_range = true;
    for (uint32_t v : tri)
      if (v >= V) {
        out.add(kValid, {t}, {},
                ctx.tri(t) + ": vertex index " + ctx.num(v) + " out of range (" +
                    std::to_string(V) + " vertices)");
        in_range = ok = false;
      }
    if (!in_range) continue;
    for (uint32_t v : tri) ctx.used[v] = 1;
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      out.add(kValid, {t}, {tri[0], tri[1], tri[2]},
              ctx.tri(t) + " repeats a vertex (zero area)");
      ok = false;
    }
  }
  for (uint32_t v = 0; v < V; ++v)
    if (ctx.used[v] && (!std::isfinite(ctx.at(v).x) || !std::isfinite(ctx.at(v).y))) {
      out.add(kValid, {}, {v}, "vertex " + ctx.num(v) + " has a non-finite coordinate");
      ok = false;
    }
  return ok;
}

// The cycle through the lexicographically least used vertex: in any embedding it is extreme,
// so on the boundary of the unbounded face. (Every local vertex is used.)
std::size_t outer_cycle(const Context& ctx) {
  const auto& pts = ctx.lpoints();
  uint32_t least = 0;
  for (uint32_t v = 1; v < pts.size(); ++v)
    if (lex_less(pts[v], pts[least])) least = v;
  for (std::size_t c = 0; c < ctx.cycles.size(); ++c)
    for (uint32_t v : ctx.cycles[c].vertices)
      if (v == least) return c;
  return SIZE_MAX;
}

// The (original) triangles along a cycle.
std::vector<uint32_t> cycle_triangles(const Context& ctx, const Cycle& c) {
  std::vector<uint32_t> t;
  for (uint32_t h : c.halfedges) t.push_back(ctx.tid(Topology::triangle_of(h)));
  return t;
}

// (4a): one cycle, convex, counter-clockwise, once around.
void check_point_set_boundary(const Context& ctx, Violations& out) {
  for (std::size_t c = 0; c < ctx.cycles.size(); ++c) {
    if (c == ctx.outer) continue;
    const Cycle& cy = ctx.cycles[c];
    out.add(kValid, cycle_triangles(ctx, cy), ctx.vids(cy.vertices),
            "gap: a second boundary cycle of " + std::to_string(cy.vertices.size()) +
                " edges through vertex " + ctx.vname(cy.vertices[0]) + " (" +
                std::to_string(ctx.cycles.size()) + " boundary cycles)");
  }
  if (ctx.outer == SIZE_MAX) return;
  const Cycle& outer = ctx.cycles[ctx.outer];
  if (auto defect = convex_once(ctx.lpoints(), outer))
    out.add(kValid, cycle_triangles(ctx, outer), {ctx.vid(defect->vertex)},
            defect->reason + " " + ctx.vname(defect->vertex) +
                " (the triangles overlap or leave a gap)");
}

// (4b): simple, pairwise disjoint cycles with L_i = 1.
void check_region_boundary(const Context& ctx, Violations& out) {
  const auto& pts = ctx.lpoints();
  if (auto contact = first_contact(pts, ctx.cycles)) {
    const auto& [e, f] = *contact;
    const Cycle &ce = ctx.cycles[e.cycle], &cf = ctx.cycles[f.cycle];
    uint32_t a = ce.vertices[e.index], b = cf.vertices[f.index];
    out.add(kValid,
            ctx.tids({Topology::triangle_of(ce.halfedges[e.index]),
                      Topology::triangle_of(cf.halfedges[f.index])}),
            ctx.vids({a, ce.vertices[(e.index + 1) % ce.vertices.size()], b,
                      cf.vertices[(f.index + 1) % cf.vertices.size()]}),
            "boundary edges from vertices " + ctx.vname(a) + " and " + ctx.vname(b) +
                " meet (the boundary is not simple: overlap)");
    return;  // L_i is only meaningful for disjoint simple cycles
  }
  for (std::size_t i = 0; i < ctx.cycles.size(); ++i) {
    const Cycle& ci = ctx.cycles[i];
    int left = 0;  // D just left of C_i's first edge, next to its first vertex
    for (const Cycle& cj : ctx.cycles) left += winding_beside(pts, cj, ci);
    if (left != 1)
      out.add(kValid, cycle_triangles(ctx, ci), ctx.vids(ci.vertices),
              "triangles along the boundary cycle through vertex " + ctx.vname(ci.vertices[0]) +
                  " are covered " + std::to_string(left) + " times (overlap)");
  }
}

// PSLGs (check_structure admits several fans only there, with disjoint sectors): every fan of
// a vertex but its first gets a copy of the vertex (local_mesh.h), and the topology is rebuilt
// over the split triangles. Twins do not change (two triangles on one edge are in one fan at
// each end), so only fans, the boundary cycles and the vertex count of each component do.
void split_vertices(Context& ctx) {
  const std::vector<uint32_t> bowties = ctx.topology->multi_boundary();
  const auto fans = open_fans(*ctx.topology, bowties);
  LocalMesh& local = *ctx.local;
  for (std::size_t i = 0; i < bowties.size(); ++i)
    for (std::size_t k = 1; k < fans[i].size(); ++k) {
      const uint32_t copy = add_copy(local, bowties[i]);
      for (uint32_t h : fans[i][k]) local.triangles[h / 3][h % 3] = copy;
    }
  ctx.topology.emplace(ctx.ltriangles(), ctx.lpoints().size(),
                       std::span<const uint32_t>(local.primary.data(), local.primary.size()));
}

}  // namespace

void check_valid(Context& ctx, Violations& out) {
  ctx.level = Level::broken;
  if (!check_indices(ctx, out)) return;
  ctx.local.emplace(make_local(ctx.mesh, ctx.used));
  ctx.topology.emplace(ctx.ltriangles(), ctx.lpoints().size());
  ctx.level = Level::indexed;
  if (!check_structure(ctx, out)) return;
  if (!ctx.topology->multi_boundary().empty()) split_vertices(ctx);
  ctx.level = Level::manifold;
  ctx.cycles = trace_cycles(*ctx.topology);
  const std::size_t before = out.count(kValid);
  if (!ctx.mesh.triangles.empty()) {
    ctx.outer = outer_cycle(ctx);
    if (ctx.outer == SIZE_MAX)
      out.add(kValid, {}, {}, "the least vertex is not on the boundary (overlap)");
    if (ctx.pslg)
      check_region_boundary(ctx, out);
    else
      check_point_set_boundary(ctx, out);
  }
  if (out.count(kValid) == before) ctx.level = Level::embedded;
}

}  // namespace circumspect::properties::detail
