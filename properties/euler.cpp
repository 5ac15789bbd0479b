// euler: V − E + F = 2 − B for every connected component (B its boundary cycles, holes
// included: a disc has χ = 1, each hole lowers it by one). For a point set, one component and
// T = 2n − b − 2, E = 3n − b − 3 with n used vertices and b boundary vertices (collinear hull
// points count). valid.cpp's covering argument implies these for a valid mesh; this is an
// independent count over the same derived adjacency.

#include <algorithm>

#include "properties/checkers.h"

namespace circumspect::properties::detail {
namespace {

const std::string kEuler = "euler";

struct Component {
  int64_t vertices = 0, faces = 0, boundary_edges = 0, cycles = 0;
  uint32_t triangle = kNone;  // a representative (local number), for the report
};

uint32_t find_root(FlatVector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];  // path halving
  return x;
}

// Labels triangles by component (union-find across twins, one sequential pass) and counts each
// component's parts. On return comp[t] is t's component number.
std::vector<Component> components(const Context& ctx, FlatVector<uint32_t>& comp) {
  const Topology& topo = *ctx.topology;
  const uint32_t T = ctx.ltriangles().size();
  comp.resize(T);
  for (uint32_t t = 0; t < T; ++t) comp[t] = t;
  for (uint32_t h = 0; h < topo.halfedge_count(); ++h) {
    uint32_t tw = topo.twin(h);
    if (tw == kNone || tw < h) continue;
    uint32_t a = find_root(comp, Topology::triangle_of(h));
    uint32_t b = find_root(comp, Topology::triangle_of(tw));
    if (a != b) comp[std::max(a, b)] = std::min(a, b);
  }
  // Linking under the smaller root and path halving keep every parent <= its child, so a
  // forward pass turns parent links into component numbers: a parent is numbered before its
  // children are reached, and each root (parent == itself) opens a component.
  std::vector<Component> comps;
  for (uint32_t t = 0; t < T; ++t) {
    if (comp[t] == t) {
      comp[t] = comps.size();
      comps.push_back({});
      comps.back().triangle = t;
    } else {
      comp[t] = comp[comp[t]];
    }
    comps[comp[t]].faces++;
  }
  for (uint32_t h = 0; h < topo.halfedge_count(); ++h)
    if (topo.is_boundary(h)) comps[comp[Topology::triangle_of(h)]].boundary_edges++;
  // Single fans: all of a vertex's triangles are in one component. Counted in triangle order
  // (memory locality), each vertex at its first triangle.
  std::vector<uint8_t> counted(topo.vertex_count(), 0);
  for (uint32_t t = 0; t < T; ++t)
    for (uint32_t v : ctx.ltriangles()[t])
      if (!counted[v]) counted[v] = 1, comps[comp[t]].vertices++;
  for (const Cycle& c : ctx.cycles) comps[comp[Topology::triangle_of(c.halfedges[0])]].cycles++;
  return comps;
}

}  // namespace

void check_euler(Context& ctx, Violations& out) {
  if (ctx.mesh.triangles.empty()) return;
  FlatVector<uint32_t> comp_of;
  std::vector<Component> comps = components(ctx, comp_of);
  for (const Component& c : comps) {
    // Each interior edge has two half-edges, each boundary edge one.
    int64_t edges = (3 * c.faces + c.boundary_edges) / 2;
    int64_t chi = c.vertices - edges + c.faces;
    if (chi != 2 - c.cycles)
      out.add(kEuler, {ctx.tid(c.triangle)}, {},
              "component of " + std::to_string(c.faces) + " triangles: V - E + F = " +
                  std::to_string(chi) + ", but its " + std::to_string(c.cycles) +
                  " boundary cycles require " + std::to_string(2 - c.cycles));
  }
  if (ctx.pslg) return;
  if (comps.size() > 1)
    out.add(kEuler, {ctx.tid(comps[1].triangle)}, {},
            "the mesh has " + std::to_string(comps.size()) +
                " components; a point set's triangulation has one");
  int64_t n = 0, b = 0, T = ctx.mesh.triangles.size(), E = 0;
  for (uint32_t v = 0; v < ctx.topology->vertex_count(); ++v) n += ctx.topology->degree(v) > 0;
  for (const Component& c : comps) {
    b += c.boundary_edges;
    E += (3 * c.faces + c.boundary_edges) / 2;
  }
  if (T != 2 * n - b - 2 || E != 3 * n - b - 3)
    out.add(kEuler, {}, {},
            "T = " + std::to_string(T) + ", E = " + std::to_string(E) +
                " with n = " + std::to_string(n) + " vertices and b = " + std::to_string(b) +
                " on the boundary; a triangulated point set has T = 2n - b - 2 = " +
                std::to_string(2 * n - b - 2) +
                ", E = 3n - b - 3 = " + std::to_string(3 * n - b - 3));
}

}  // namespace circumspect::properties::detail
