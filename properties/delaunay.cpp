// delaunay / constrained-delaunay: every interior edge is locally Delaunay — the apex of each
// neighbouring triangle is not strictly inside the other's circumcircle (exact incircle;
// exactly cocircular quadruples are legal). In a valid triangulation this local condition on
// every edge is equivalent to the global empty-circle property (Delaunay's lemma), which
// delaunay_global checks by brute force as an independent witness.
// constrained-delaunay exempts the edges that lie on input segments (constraints.h chains).

#include <algorithm>

#include "oracle/exact.h"
#include "properties/checkers.h"
#include "properties/constraints.h"

namespace circumspect::properties::detail {

void check_delaunay(Context& ctx, Violations& out, bool exempt_constraints) {
  const std::string property = exempt_constraints ? "constrained-delaunay" : "delaunay";
  const Topology& topo = *ctx.topology;
  const ConstraintChains* chains = exempt_constraints ? &chains_of(ctx) : nullptr;
  const bool any_exempt = chains && !chains->edges.empty();
  const uint32_t H = topo.halfedge_count();
  for (uint32_t h = 0; h < H; ++h) {
    uint32_t tw = topo.twin(h);
    if (tw == kNone || tw < h) continue;  // each interior edge once
    uint32_t a = topo.origin(h), b = topo.dest(h), c = topo.apex(h), d = topo.apex(tw);
    if (oracle::incircle(ctx.lp(a), ctx.lp(b), ctx.lp(c), ctx.lp(d)) <= 0) continue;
    if (any_exempt && chains->contains(a, b)) continue;
    out.add(property, ctx.tids({Topology::triangle_of(h), Topology::triangle_of(tw)}),
            ctx.vids({a, b, c, d}),
            ctx.sorted_ename(a, b) + " is not locally Delaunay: vertex " + ctx.vname(d) +
                " is inside the circumcircle of " + ctx.tname(Topology::triangle_of(h)));
  }
}

}  // namespace circumspect::properties::detail

namespace circumspect::properties {

std::vector<Violation> delaunay_global(const Input& input, const Mesh& mesh, unsigned index_base) {
  detail::Violations out;
  const auto& pts = mesh.vertices;
  std::vector<Point> witnesses = input.points;
  std::vector<uint32_t> witness_index(input.points.size());
  for (uint32_t i = 0; i < witness_index.size(); ++i) witness_index[i] = i;
  std::vector<uint8_t> used(pts.size(), 0);
  for (const Triangle& t : mesh.triangles)
    for (uint32_t v : t)
      if (v < pts.size()) used[v] = 1;
  for (uint32_t v = 0; v < pts.size(); ++v)
    if (used[v] && (v >= input.points.size() || !(pts[v] == input.points[v]))) {
      witnesses.push_back(pts[v]);
      witness_index.push_back(v);
    }
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    if (tri[0] >= pts.size() || tri[1] >= pts.size() || tri[2] >= pts.size()) continue;
    const Point &a = pts[tri[0]], &b = pts[tri[1]], &c = pts[tri[2]];
    int o = oracle::orient2d(a, b, c);
    if (o == 0) continue;  // no circumcircle; `valid` reports it
    for (std::size_t w = 0; w < witnesses.size(); ++w) {
      if (o * oracle::incircle(a, b, c, witnesses[w]) <= 0) continue;
      out.add("delaunay", {t}, {tri[0], tri[1], tri[2], witness_index[w]},
              "vertex " + detail::index_text(witness_index[w], index_base) +
                  " is strictly inside the circumcircle of " +
                  detail::tri_text(t, tri, index_base));
    }
  }
  return out.take();
}

}  // namespace circumspect::properties
