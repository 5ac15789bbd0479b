#include "properties/local_mesh.h"

#include <algorithm>
#include <array>

namespace circumspect::properties::detail {
namespace {

constexpr uint32_t kNoVertex = UINT32_MAX;

// Stable LSD radix sort of records by a 32-bit key, 11 bits a pass, only as many passes as
// `max_key` needs.
template <class R, class Key>
void radix_sort(FlatVector<R>& a, uint32_t max_key, Key key) {
  constexpr int kBits = 11;
  constexpr uint32_t kMask = (1u << kBits) - 1;
  FlatVector<R> tmp(a.size());
  for (int shift = 0; shift < 32 && (max_key >> shift) != 0; shift += kBits) {
    std::array<uint32_t, kMask + 2> start{};
    for (const R& r : a) ++start[((key(r) >> shift) & kMask) + 1];
    for (uint32_t b = 0; b <= kMask; ++b) start[b + 1] += start[b];
    for (const R& r : a) tmp[start[(key(r) >> shift) & kMask]++] = r;
    a.swap(tmp);
  }
}

// Bits of x and y interleaved: the Z-order (Morton) index of a 16 × 16-bit cell.
uint32_t morton(uint32_t x, uint32_t y) {
  auto spread = [](uint32_t v) {
    v = (v | (v << 8)) & 0x00FF00FFu;
    v = (v | (v << 4)) & 0x0F0F0F0Fu;
    v = (v | (v << 2)) & 0x33333333u;
    v = (v | (v << 1)) & 0x55555555u;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

// A coordinate's 16-bit cell in [lo, hi]; halves first so that hi − lo cannot overflow. Only
// locality depends on it: any value would be correct.
uint32_t cell(double v, double lo, double hi) {
  double span = hi / 2 - lo / 2;
  if (!(span > 0)) return 0;
  double t = (v / 2 - lo / 2) / span;
  return static_cast<uint32_t>(std::clamp(t, 0.0, 1.0) * 65535.0);
}

struct VertexRecord {
  uint32_t key, id;
  Point p;
};
struct TriangleRecord {
  uint32_t key, id;
  Triangle t;
};

}  // namespace

LocalMesh make_local(const Mesh& mesh, const std::vector<uint8_t>& used) {
  LocalMesh lm;
  const std::size_t V = mesh.vertices.size(), T = mesh.triangles.size();
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool any = false;
  for (uint32_t v = 0; v < V; ++v) {
    if (!used[v]) continue;
    const Point& p = mesh.vertices[v];
    x0 = any ? std::min(x0, p.x) : p.x, x1 = any ? std::max(x1, p.x) : p.x;
    y0 = any ? std::min(y0, p.y) : p.y, y1 = any ? std::max(y1, p.y) : p.y;
    any = true;
  }
  FlatVector<VertexRecord> verts;
  verts.reserve(V);
  for (uint32_t v = 0; v < V; ++v)
    if (used[v]) {
      const Point& p = mesh.vertices[v];
      verts.push_back({morton(cell(p.x, x0, x1), cell(p.y, y0, y1)), v, p});
    }
  radix_sort(verts, UINT32_MAX, [](const VertexRecord& r) { return r.key; });
  lm.points.resize(verts.size());
  lm.vertex_id.resize(verts.size());
  lm.local_of.assign(V, kNoVertex);
  for (uint32_t l = 0; l < verts.size(); ++l) {
    lm.points[l] = verts[l].p;
    lm.vertex_id[l] = verts[l].id;
    lm.local_of[verts[l].id] = l;
  }
  FlatVector<TriangleRecord> tris(T);
  for (uint32_t t = 0; t < T; ++t) {
    const Triangle& o = mesh.triangles[t];
    Triangle l = {lm.local_of[o[0]], lm.local_of[o[1]], lm.local_of[o[2]]};
    tris[t] = {std::min({l[0], l[1], l[2]}), t, l};
  }
  const uint32_t max_key = verts.empty() ? 0 : uint32_t(verts.size() - 1);
  radix_sort(tris, max_key, [](const TriangleRecord& r) { return r.key; });
  lm.triangles.resize(T);
  lm.triangle_id.resize(T);
  for (uint32_t t = 0; t < T; ++t) {
    lm.triangles[t] = tris[t].t;
    lm.triangle_id[t] = tris[t].id;
  }
  return lm;
}

uint32_t add_copy(LocalMesh& lm, uint32_t v) {
  if (lm.primary.empty()) {
    lm.primary.resize(lm.points.size());
    for (uint32_t u = 0; u < lm.primary.size(); ++u) lm.primary[u] = u;
  }
  const uint32_t c = lm.points.size();
  const Point p = lm.points[v];  // a copy: push_back may reallocate under a reference
  lm.points.push_back(p);
  lm.vertex_id.push_back(lm.vertex_id[v]);
  lm.primary.push_back(lm.primary[v]);
  return c;
}

}  // namespace circumspect::properties::detail
