// constraints: each input segment is present in the mesh, whole or as a chain of exactly
// collinear subsegments, and each of the mesh's own listed segments is an edge on an input
// segment.

#include "properties/constraints.h"

#include <algorithm>

#include "oracle/exact.h"
#include "properties/checkers.h"
#include "properties/hull.h"

namespace circumspect::properties::detail {
namespace {

const std::string kConstraints = "constraints";

// The neighbour of v on (v, b] and on the line a→b, or kNone. A neighbour of v is the far end of
// an outgoing half-edge or the apex of one (the apex covers the last vertex of an open fan).
// Local numbers, like everything traced here.
uint32_t step(const Context& ctx, uint32_t v, const Point& a, const Point& b, const Along& along) {
  const Topology& topo = *ctx.topology;
  uint32_t found = kNone;
  topo.for_each_out(v, [&](uint32_t h) {
    for (uint32_t w : {topo.dest(h), topo.apex(h)}) {
      const Point& p = ctx.lp(w);
      if (found == kNone && along.before(ctx.lp(v), p) && !along.before(b, p) &&
          oracle::orient2d(a, b, p) == 0)
        found = w;
    }
  });
  return found;
}

// Why no chain leaves v toward pb: the triangle at v whose corner contains the direction to pb,
// and its opposite edge, which then crosses the segment. a, b are the segment's original
// vertex numbers, v local (kNone when the walk could not start: a unused).
MissingSegment diagnose(const Context& ctx, uint32_t s, uint32_t v, uint32_t a, uint32_t b,
                        const Point& pb) {
  const Topology& topo = *ctx.topology;
  std::string name =
      "segment " + ctx.num(s) + " (" + ctx.num(a) + ", " + ctx.num(b) + ") is missing: ";
  if (v == kNone) return {s, {}, {a, b}, name + "vertex " + ctx.num(a) + " is in no triangle"};
  MissingSegment m{
      s, {}, {a, b, ctx.vid(v)}, name + "no edge leaves vertex " + ctx.vname(v) + " along it"};
  bool found = false;
  topo.for_each_out(v, [&](uint32_t h) {
    uint32_t p = topo.dest(h), q = topo.apex(h);
    if (!found && oracle::orient2d(ctx.lp(v), ctx.lp(p), pb) > 0 &&
        oracle::orient2d(ctx.lp(v), ctx.lp(q), pb) < 0) {
      m = {s,
           {ctx.tid(Topology::triangle_of(h))},
           {a, b, ctx.vid(p), ctx.vid(q)},
           name + ctx.ename(p, q) + " crosses it"};
      found = true;
    }
  });
  return m;
}

bool meets_open_triangle(const Point& p, const Point& q, const Point& a, const Point& b,
                         const Point& c) {
  // Separating lines (the open triangle is convex, the segment closed): a triangle edge with
  // both segment ends on or outside it, or the segment's line with the triangle on one side.
  const Point* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i)
    if (oracle::orient2d(*v[i], *v[(i + 1) % 3], p) <= 0 &&
        oracle::orient2d(*v[i], *v[(i + 1) % 3], q) <= 0)
      return false;
  if (p == q) return true;  // a point inside the open triangle
  int sa = oracle::orient2d(p, q, a), sb = oracle::orient2d(p, q, b),
      sc = oracle::orient2d(p, q, c);
  if ((sa >= 0 && sb >= 0 && sc >= 0) || (sa <= 0 && sb <= 0 && sc <= 0)) return false;
  return true;
}

}  // namespace

bool touches_interior(const Context& ctx, const Point& p, const Point& q) {
  for (const Triangle& t : ctx.ltriangles()) {
    const Point &a = ctx.lp(t[0]), &b = ctx.lp(t[1]), &c = ctx.lp(t[2]);
    if (std::max({a.x, b.x, c.x}) < std::min(p.x, q.x) ||
        std::min({a.x, b.x, c.x}) > std::max(p.x, q.x) ||
        std::max({a.y, b.y, c.y}) < std::min(p.y, q.y) ||
        std::min({a.y, b.y, c.y}) > std::max(p.y, q.y))
      continue;
    if (meets_open_triangle(p, q, a, b, c)) return true;
  }
  return false;
}

std::vector<MissingSegment> trace_constraints(Context& ctx) {
  std::vector<MissingSegment> missing;
  ConstraintChains chains;
  const std::size_t n = ctx.input.points.size();
  for (uint32_t s = 0; s < ctx.input.segments.size(); ++s) {
    auto [i, j] = ctx.input.segments[s];
    if (i >= n || j >= n) {
      missing.push_back({s, {}, {}, "segment " + ctx.num(s) + " has an index out of range"});
      continue;
    }
    uint32_t a = ctx.points.rep[i], b = ctx.points.rep[j];
    // A point, or a mesh with fewer vertices than the input (`vertices` reports that).
    if (a == b || std::max(a, b) >= ctx.mesh.vertices.size()) continue;
    const Point &pa = ctx.at(a), &pb = ctx.at(b);
    const uint32_t la = ctx.local->local_of[a], lb = ctx.local->local_of[b];  // kNone: unused
    Along along(pa, pb);
    std::vector<uint64_t> chain;
    uint32_t v = la;
    while (v != kNone && v != lb) {
      uint32_t w = step(ctx, v, pa, pb, along);
      if (w != kNone) chain.push_back(edge_key(v, w));
      if (w == kNone && touches_interior(ctx, pa, pb))
        missing.push_back(diagnose(ctx, s, v, a, b, pb));
      v = w;
    }
    if (v == kNone && la == kNone && touches_interior(ctx, pa, pb))
      missing.push_back(diagnose(ctx, s, kNone, a, b, pb));
    if (v != kNone && v == lb) chains.edges.insert(chains.edges.end(), chain.begin(), chain.end());
  }
  std::sort(chains.edges.begin(), chains.edges.end());
  chains.edges.erase(std::unique(chains.edges.begin(), chains.edges.end()), chains.edges.end());
  ctx.chains = std::move(chains);
  return missing;
}

const ConstraintChains& chains_of(Context& ctx) {
  if (!ctx.chains) trace_constraints(ctx);
  return *ctx.chains;
}

namespace {

void check_mesh_segments(const Context& ctx, Violations& out) {
  const std::size_t V = ctx.mesh.vertices.size();
  for (uint32_t k = 0; k < ctx.mesh.segments.size(); ++k) {
    auto [u, v] = ctx.mesh.segments[k];
    std::string name = "mesh segment " + ctx.num(k) + " (" + ctx.num(u) + ", " + ctx.num(v) + ")";
    if (u >= V || v >= V) {
      out.add(kConstraints, {}, {}, name + " has a vertex index out of range");
      continue;
    }
    const uint32_t lu = ctx.local->local_of[u], lv = ctx.local->local_of[v];
    const Topology& topo = *ctx.topology;
    if (lu == kNone || lv == kNone || (topo.find(lu, lv) == kNone && topo.find(lv, lu) == kNone)) {
      out.add(kConstraints, {}, {u, v}, name + " is not an edge of the mesh");
    } else if (!ctx.chains->contains(lu, lv)) {
      out.add(kConstraints, {}, {u, v}, name + " does not lie on any input segment");
    }
  }
}

}  // namespace

void check_constraints(Context& ctx, Violations& out) {
  for (MissingSegment& m : trace_constraints(ctx))
    out.add(kConstraints, std::move(m.triangles), std::move(m.vertices), std::move(m.reason));
  check_mesh_segments(ctx, out);
}

}  // namespace circumspect::properties::detail
