// valid, layer 2: the local premises of valid.cpp's covering argument — every triangle strictly
// counter-clockwise, no directed edge used twice (so no edge in more than two triangles and no
// repeated triangle), and every vertex link a single fan.

#include <algorithm>
#include <array>

#include "oracle/exact.h"
#include "properties/checkers.h"

namespace circumspect::properties::detail {
namespace {

const std::string kValid = "valid";

bool check_orientation(const Context& ctx, Violations& out) {
  bool ok = true;
  const auto& tris = ctx.mesh.triangles;
  const Point* pts = ctx.mesh.vertices.data();
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Triangle& tri = tris[t];
    if (t + 8 < tris.size())  // overlap the cache misses of unrelated vertex numbers
      for (uint32_t v : tris[t + 8]) __builtin_prefetch(pts + v);
    int o = oracle::orient2d(ctx.at(tri[0]), ctx.at(tri[1]), ctx.at(tri[2]));
    if (o > 0) continue;
    ok = false;
    out.add(kValid, {t}, {tri[0], tri[1], tri[2]},
            tri_text(t, tri) + (o < 0 ? " is clockwise" : " has zero area (collinear vertices)"));
  }
  return ok;
}

std::array<uint32_t, 3> sorted_vertices(const Triangle& t) {
  std::array<uint32_t, 3> s = t;
  std::sort(s.begin(), s.end());
  return s;
}

// One irregular edge (topology.h): a directed edge used twice, or three or more triangles.
void report_irregular(const Context& ctx, const std::vector<uint32_t>& group, Violations& out) {
  const Topology& topo = *ctx.topology;
  const auto& tris = ctx.mesh.triangles;
  uint32_t u = std::min(topo.origin(group[0]), topo.dest(group[0]));
  uint32_t x = std::max(topo.origin(group[0]), topo.dest(group[0]));
  std::vector<uint32_t> ts;
  for (uint32_t h : group) ts.push_back(Topology::triangle_of(h));
  if (group.size() > 2)
    out.add(kValid, ts, {u, x},
            edge_text(u, x) + " is in " + std::to_string(group.size()) + " triangles");
  for (std::size_t i = 0; i < group.size(); ++i)
    for (std::size_t j = i + 1; j < group.size(); ++j) {
      if (topo.origin(group[i]) != topo.origin(group[j])) continue;  // opposite: a legal pair
      uint32_t t1 = ts[i], t2 = ts[j];
      auto s1 = sorted_vertices(tris[t1]);
      if (s1 == sorted_vertices(tris[t2])) {
        if (topo.origin(group[i]) == s1[0])  // once per pair, not once per shared edge
          out.add(
              kValid, {t1, t2}, {s1[0], s1[1], s1[2]},
              "repeated triangle: " + tri_text(t1, tris[t1]) + " and " + tri_text(t2, tris[t2]));
      } else if (group.size() == 2) {
        uint32_t a = topo.origin(group[i]), b = topo.dest(group[i]);
        out.add(kValid, {t1, t2}, {a, b},
                "directed " + edge_text(a, b) + " is used by triangles " + std::to_string(t1) +
                    " and " + std::to_string(t2) + " (they overlap)");
      }
    }
}

bool check_edge_use(const Context& ctx, Violations& out) {
  const Topology& topo = *ctx.topology;
  for (const auto& group : topo.irregular()) report_irregular(ctx, group, out);
  bool ok = topo.irregular().empty();
  // A triangle repeated with the opposite orientation matches its copy on all three edges; one
  // of the two is clockwise (reported above), but name the pair too.
  const auto& tris = ctx.mesh.triangles;
  for (uint32_t h = 0; h < topo.halfedge_count(); ++h) {
    uint32_t tw = topo.twin(h);
    uint32_t t1 = Topology::triangle_of(h);
    if (tw == kNone || topo.apex(h) != topo.apex(tw)) continue;
    uint32_t t2 = Topology::triangle_of(tw);
    auto s = sorted_vertices(tris[t1]);
    if (t1 < t2 && topo.origin(h) == s[0]) {
      out.add(kValid, {t1, t2}, {s[0], s[1], s[2]},
              "repeated triangle (reversed): " + tri_text(t1, tris[t1]) + " and " +
                  tri_text(t2, tris[t2]));
      ok = false;
    }
  }
  return ok;
}

// Whether v's triangles form one fan: walking counter-clockwise from a boundary half-edge (or
// any, if v has none) visits all of them.
bool single_fan(const Topology& topo, uint32_t v) {
  const uint32_t start = topo.first_out(v);  // a boundary half-edge if v has one
  uint32_t steps = 0;
  for (uint32_t h = start; h != kNone && steps <= topo.degree(v);) {
    ++steps;
    h = topo.twin(Topology::prev(h));  // the next triangle counter-clockwise around v
    if (h == start) break;
  }
  return steps == topo.degree(v);
}

bool check_fans(const Context& ctx, Violations& out) {
  const Topology& topo = *ctx.topology;
  const auto& tris = ctx.mesh.triangles;
  bool ok = true;
  // Vertices in order of first appearance in the triangle list, for memory locality.
  std::vector<uint8_t> seen(topo.vertex_count(), 0);
  for (const Triangle& tri : tris)
    for (uint32_t v : tri) {
      if (seen[v] || (seen[v] = 1, single_fan(topo, v))) continue;
      ok = false;
      std::vector<uint32_t> ts;
      if (out.wants(kValid))  // a full scan, but only for the violations that are listed
        for (uint32_t t = 0; t < tris.size(); ++t)
          if (tris[t][0] == v || tris[t][1] == v || tris[t][2] == v) ts.push_back(t);
      out.add(
          kValid, ts, {v},
          "the triangles around vertex " + std::to_string(v) + " form more than one fan (bow-tie)");
    }
  return ok;
}

}  // namespace

bool check_structure(const Context& ctx, Violations& out) {
  bool oriented = check_orientation(ctx, out);
  bool edges = check_edge_use(ctx, out);
  // Fans are only meaningful once each half-edge has at most one twin.
  bool fans = edges && check_fans(ctx, out);
  return oriented && edges && fans;
}

}  // namespace circumspect::properties::detail
