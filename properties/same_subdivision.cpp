// same-subdivision: two meshes of one input are the same answer when their Delaunay
// subdivisions agree (DESIGN.md). In each mesh, triangles are merged across every interior edge
// whose four points are exactly cocircular (oracle::incircle == 0); each region is then
// identified by its boundary — the set of its directed boundary edges, by coordinates, so the
// two meshes need not number Steiner points alike. A region's boundary chain determines the
// region (by winding number), so equal boundary sets mean equal regions. Steiner points of the
// two meshes within tolerance of each other are taken as one (check.h) before comparing.

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/check.h"
#include "properties/segment_index.h"
#include "properties/topology.h"
#include "properties/violations.h"

namespace circumspect::properties {
namespace {

using detail::kNone;
using detail::Topology;
using Edge = std::array<double, 4>;  // (ax, ay, bx, by), -0.0 normalised to 0.0

struct Subdivision {
  std::vector<uint32_t> region_of;               // per triangle
  std::vector<std::pair<uint32_t, Edge>> edges;  // (region, boundary edge), sorted
  std::vector<std::size_t> begin;                // per region: its span in `edges`
  std::vector<uint32_t> order;                   // regions sorted by their edge lists
};

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

double norm(double v) { return v == 0 ? 0.0 : v; }

std::string mesh_problem(const Mesh& m) {
  for (const Point& p : m.vertices)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return "has a non-finite vertex";
  for (const Triangle& t : m.triangles) {
    for (uint32_t v : t)
      if (v >= m.vertices.size()) return "has a triangle index out of range";
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return "has a triangle repeating a vertex";
  }
  return {};
}

Subdivision subdivide(const Mesh& m) {
  Topology topo(m.triangles, m.vertices.size());
  const auto& p = m.vertices;
  Subdivision s;
  std::vector<uint32_t> parent(m.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (uint32_t h = 0; h < topo.halfedge_count(); ++h) {
    uint32_t tw = topo.twin(h);
    if (tw == kNone || tw < h) continue;
    if (oracle::incircle(p[topo.origin(h)], p[topo.dest(h)], p[topo.apex(h)], p[topo.apex(tw)]) !=
        0)
      continue;
    uint32_t a = find_root(parent, Topology::triangle_of(h));
    uint32_t b = find_root(parent, Topology::triangle_of(tw));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<uint32_t> number(m.triangles.size(), kNone);
  uint32_t regions = 0;
  s.region_of.resize(m.triangles.size());
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    uint32_t r = find_root(parent, t);
    if (number[r] == kNone) number[r] = regions++;
    s.region_of[t] = number[r];
  }
  for (uint32_t h = 0; h < topo.halfedge_count(); ++h) {
    uint32_t tw = topo.twin(h), r = s.region_of[Topology::triangle_of(h)];
    if (tw != kNone && s.region_of[Topology::triangle_of(tw)] == r) continue;
    const Point &a = p[topo.origin(h)], &b = p[topo.dest(h)];
    s.edges.push_back({r, Edge{norm(a.x), norm(a.y), norm(b.x), norm(b.y)}});
  }
  std::sort(s.edges.begin(), s.edges.end());
  s.begin.assign(regions + 1, s.edges.size());
  for (std::size_t i = s.edges.size(); i-- > 0;) s.begin[s.edges[i].first] = i;
  s.order.resize(regions);
  std::iota(s.order.begin(), s.order.end(), 0);
  std::sort(s.order.begin(), s.order.end(), [&](uint32_t x, uint32_t y) {
    return std::lexicographical_compare(
        s.edges.begin() + s.begin[x], s.edges.begin() + s.begin[x + 1],
        s.edges.begin() + s.begin[y], s.edges.begin() + s.begin[y + 1],
        [](const auto& e, const auto& f) { return e.second < f.second; });
  });
  return s;
}

// -1, 0, +1: region x of s against region y of t, by boundary edge lists.
int compare(const Subdivision& s, uint32_t x, const Subdivision& t, uint32_t y) {
  std::size_t i = s.begin[x], j = t.begin[y];
  for (; i < s.begin[x + 1] && j < t.begin[y + 1]; ++i, ++j) {
    if (s.edges[i].second < t.edges[j].second) return -1;
    if (t.edges[j].second < s.edges[i].second) return 1;
  }
  if (i < s.begin[x + 1]) return 1;
  if (j < t.begin[y + 1]) return -1;
  return 0;
}

Violation describe(const Mesh& m, const Subdivision& s, uint32_t region, const char* self,
                   const char* other, unsigned index_base) {
  Violation v{"same-subdivision", {}, {}, {}};
  for (uint32_t t = 0; t < m.triangles.size(); ++t)
    if (s.region_of[t] == region) {
      v.triangles.push_back(t);
      v.vertices.insert(v.vertices.end(), m.triangles[t].begin(), m.triangles[t].end());
    }
  std::sort(v.vertices.begin(), v.vertices.end());
  v.vertices.erase(std::unique(v.vertices.begin(), v.vertices.end()), v.vertices.end());
  v.reason = std::string("a region of mesh ") + self + " (" + std::to_string(v.triangles.size()) +
             " triangles, " + std::to_string(v.vertices.size()) + " vertices, first " +
             detail::index_text(v.vertices.front(), index_base) + ") is not a region of mesh " +
             other;
  return v;
}

// b's vertices with each Steiner vertex (index >= n) moved onto the nearest Steiner vertex of a
// within tolerance of it (check.h). a's Steiner vertices are sorted by x, and only those in the
// widened box of each of b's are tested exactly.
std::vector<Point> matched_vertices(const Mesh& a, const Mesh& b, std::size_t n) {
  std::vector<Point> out = b.vertices;
  std::vector<uint32_t> steiner;
  for (uint32_t v = n; v < a.vertices.size(); ++v) steiner.push_back(v);
  if (steiner.empty()) return out;
  const auto& pa = a.vertices;
  std::sort(steiner.begin(), steiner.end(), [&](uint32_t u, uint32_t v) {
    return pa[u].x < pa[v].x || (pa[u].x == pa[v].x && u < v);
  });
  for (std::size_t j = n; j < b.vertices.size(); ++j) {
    const Point& q = b.vertices[j];
    const double m = std::max(std::abs(q.x), std::abs(q.y));
    const double reach = detail::tolerance_reach(m);
    auto first = std::lower_bound(steiner.begin(), steiner.end(), q.x - reach,
                                  [&](uint32_t v, double x) { return pa[v].x < x; });
    uint32_t best = kNone;
    for (auto it = first; it != steiner.end() && pa[*it].x <= q.x + reach; ++it) {
      const Point& p = pa[*it];
      if (!detail::in_widened_box(q, q, m, p) || !oracle::within_tolerance(p, p, q)) continue;
      if (best == kNone || oracle::compare_distances(q, p, pa[best]) < 0 ||
          (oracle::compare_distances(q, p, pa[best]) == 0 && *it < best))
        best = *it;
    }
    if (best != kNone) out[j] = pa[best];
  }
  return out;
}

}  // namespace

std::vector<Violation> same_subdivision(const Input& input, const Mesh& a, const Mesh& b,
                                        unsigned index_base) {
  for (auto [m, name] : {std::pair{&a, "A"}, std::pair{&b, "B"}}) {
    std::string problem = mesh_problem(*m);
    if (!problem.empty())
      return {{"same-subdivision", {}, {}, std::string("mesh ") + name + " " + problem}};
  }
  Mesh matched{matched_vertices(a, b, input.points.size()), b.triangles, b.segments};
  Subdivision sa = subdivide(a), sb = subdivide(matched);
  std::size_t i = 0, j = 0;
  while (i < sa.order.size() || j < sb.order.size()) {
    int c = i == sa.order.size()   ? 1
            : j == sb.order.size() ? -1
                                   : compare(sa, sa.order[i], sb, sb.order[j]);
    if (c < 0) return {describe(a, sa, sa.order[i], "A", "B", index_base)};
    if (c > 0) return {describe(matched, sb, sb.order[j], "B", "A", index_base)};
    ++i, ++j;
  }
  return {};
}

}  // namespace circumspect::properties
