// valid, layer 2: the local premises of valid.cpp's covering argument — every triangle strictly
// counter-clockwise, no directed edge used twice (so no edge in more than two triangles and no
// repeated triangle), and every vertex link a single fan or, for a PSLG, several open fans with
// pairwise disjoint angular sectors (a bow-tie where kept regions touch; valid.cpp splits it).

#include <algorithm>
#include <array>

#include "oracle/exact.h"
#include "properties/checkers.h"

namespace circumspect::properties::detail {
namespace {

const std::string kValid = "valid";

bool check_orientation(const Context& ctx, Violations& out) {
  bool ok = true;
  const auto& tris = ctx.ltriangles();
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Triangle& tri = tris[t];
    int o = oracle::orient2d(ctx.lp(tri[0]), ctx.lp(tri[1]), ctx.lp(tri[2]));
    if (o > 0) continue;
    ok = false;
    out.add(kValid, {ctx.tid(t)}, ctx.vids({tri[0], tri[1], tri[2]}),
            ctx.tname(t) + (o < 0 ? " is clockwise" : " has zero area (collinear vertices)"));
  }
  return ok;
}

std::array<uint32_t, 3> sorted_vertices(const Triangle& t) {
  std::array<uint32_t, 3> s = t;
  std::sort(s.begin(), s.end());
  return s;
}

// Repeated triangles among the half-edges of one edge: same direction and the same third
// vertex. Sorting by (direction, apex) makes copies adjacent, so a "book" of many triangles on
// one edge costs O(g log g), not O(g²). Each pair is reported at the edge leaving the copies'
// least vertex only, not once per shared edge.
void report_repeats(const Context& ctx, std::vector<uint32_t> group, Violations& out) {
  const Topology& topo = *ctx.topology;
  auto key = [&](uint32_t h) { return std::pair{topo.origin(h), topo.apex(h)}; };
  std::sort(group.begin(), group.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  for (std::size_t i = 0; i + 1 < group.size(); ++i) {
    if (key(group[i]) != key(group[i + 1])) continue;
    auto s = sorted_vertices(ctx.ltriangles()[Topology::triangle_of(group[i])]);
    if (topo.origin(group[i]) != s[0]) continue;
    uint32_t t1 = ctx.tid(Topology::triangle_of(group[i]));
    uint32_t t2 = ctx.tid(Topology::triangle_of(group[i + 1]));
    if (t1 > t2) std::swap(t1, t2);
    out.add(kValid, {t1, t2}, ctx.vids({s[0], s[1], s[2]}),
            "repeated triangle: " + ctx.tri(t1) + " and " + ctx.tri(t2));
  }
}

// One irregular edge (topology.h): a directed edge used twice, or three or more triangles.
void report_irregular(const Context& ctx, const std::vector<uint32_t>& group, Violations& out) {
  const Topology& topo = *ctx.topology;
  uint32_t u = topo.origin(group[0]), x = topo.dest(group[0]);
  if (group.size() > 2) {
    std::vector<uint32_t> ts;
    for (std::size_t i = 0; i < group.size() && i < 1000; ++i)  // the first 1000 are plenty
      ts.push_back(ctx.tid(Topology::triangle_of(group[i])));
    std::sort(ts.begin(), ts.end());
    out.add(kValid, ts, ctx.vids({u, x}),
            ctx.sorted_ename(u, x) + " is in " + std::to_string(group.size()) + " triangles");
  } else if (topo.origin(group[0]) == topo.origin(group[1]) &&
             topo.apex(group[0]) != topo.apex(group[1])) {
    uint32_t t1 = ctx.tid(Topology::triangle_of(group[0]));
    uint32_t t2 = ctx.tid(Topology::triangle_of(group[1]));
    if (t1 > t2) std::swap(t1, t2);
    out.add(kValid, {t1, t2}, ctx.vids({u, x}),
            "directed " + ctx.ename(u, x) + " is used by triangles " + ctx.num(t1) + " and " +
                ctx.num(t2) + " (they overlap)");
  }
  report_repeats(ctx, group, out);
}

bool check_edge_use(const Context& ctx, Violations& out) {
  const Topology& topo = *ctx.topology;
  for (const auto& group : topo.irregular()) report_irregular(ctx, group, out);
  bool ok = topo.irregular().empty();
  // A triangle repeated with the opposite orientation matches its copy on all three edges; one
  // of the two is clockwise (reported above), but name the pair too.
  const auto& tris = ctx.ltriangles();
  for (uint32_t h = 0; h < topo.halfedge_count(); ++h) {
    uint32_t tw = topo.twin(h);
    uint32_t t1 = Topology::triangle_of(h);
    if (tw == kNone || topo.apex(h) != topo.apex(tw)) continue;
    uint32_t t2 = Topology::triangle_of(tw);
    auto s = sorted_vertices(tris[t1]);
    if (t1 < t2 && topo.origin(h) == s[0]) {
      uint32_t a = std::min(ctx.tid(t1), ctx.tid(t2)), b = std::max(ctx.tid(t1), ctx.tid(t2));
      out.add(kValid, {a, b}, ctx.vids({s[0], s[1], s[2]}),
              "repeated triangle (reversed): " + ctx.tri(a) + " and " + ctx.tri(b));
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

// Direction of a → b in [0, π) ("upper") or [π, 2π); exact (comparisons only).
bool upper(const Point& a, const Point& b) { return b.y > a.y || (b.y == a.y && b.x > a.x); }

// Whether the direction v → a comes strictly before v → b counter-clockwise from (1, 0).
bool angle_before(const Point& v, const Point& a, const Point& b) {
  if (upper(v, a) != upper(v, b)) return upper(v, a);
  return oracle::orient2d(v, a, b) > 0;
}

// PSLGs: v's triangles form several open fans (a bow-tie), which a carved domain allows when the
// fans' angular sectors are disjoint (valid.cpp, "split vertices"). Each fan sweeps
// counter-clockwise from its first ray (the far end of its boundary half-edge leaving v) through
// one ray per triangle, each step turning by less than half a turn. With the fans ordered by
// their first rays, the sectors are disjoint (as closed sectors, meeting only at v) exactly when
// no fan's sweep reaches the first ray of the next: a sweep that passed it would meet it inside
// one step, and that step's half-open arc (r, r'] contains n exactly when
// orient(v, r, n) > 0 and orient(v, n, r') >= 0 (the arc is less than half a turn).
// True when they are disjoint; otherwise reports the two fans that overlap.
bool fans_disjoint(const Context& ctx, uint32_t v, std::vector<std::vector<uint32_t>> fans,
                   Violations& out) {
  const Topology& topo = *ctx.topology;
  const Point& pv = ctx.lp(v);
  auto first_ray = [&](const std::vector<uint32_t>& f) -> const Point& {
    return ctx.lp(topo.dest(f.front()));
  };
  std::sort(fans.begin(), fans.end(), [&](const auto& f, const auto& g) {
    return angle_before(pv, first_ray(f), first_ray(g));
  });
  for (std::size_t i = 0; i < fans.size(); ++i) {
    const auto& fan = fans[i];
    const auto& next = fans[(i + 1) % fans.size()];
    const Point& n = first_ray(next);
    bool overlap = !angle_before(pv, first_ray(fan), n) && !angle_before(pv, n, first_ray(fan));
    for (std::size_t j = 0; j < fan.size() && !overlap; ++j) {
      const Point& r = ctx.lp(topo.dest(fan[j]));
      const Point& r2 = ctx.lp(topo.apex(fan[j]));
      overlap = oracle::orient2d(pv, r, n) > 0 && oracle::orient2d(pv, n, r2) >= 0;
    }
    if (!overlap) continue;
    std::vector<uint32_t> ts;
    for (const auto* f : {&fan, &next})
      for (uint32_t h : *f) ts.push_back(ctx.tid(Topology::triangle_of(h)));
    std::sort(ts.begin(), ts.end());
    out.add(kValid, ts, {ctx.vid(v)},
            "two fans of triangles around vertex " + ctx.vname(v) +
                " overlap (their angular sectors are not disjoint)");
    return false;
  }
  return true;
}

bool check_fans(const Context& ctx, Violations& out) {
  const Topology& topo = *ctx.topology;
  const auto& tris = ctx.ltriangles();
  bool ok = true;
  std::vector<uint32_t> bowties;  // PSLGs: several open fans, decided below
  // Vertices in order of first appearance in the triangle list, for memory locality.
  std::vector<uint8_t> seen(topo.vertex_count(), 0);
  for (const Triangle& tri : tris)
    for (uint32_t v : tri) {
      if (seen[v] || (seen[v] = 1, single_fan(topo, v))) continue;
      if (ctx.pslg && std::binary_search(topo.multi_boundary().begin(),
                                         topo.multi_boundary().end(), v)) {
        bowties.push_back(v);
        continue;
      }
      ok = false;
      std::vector<uint32_t> ts;
      if (out.wants(kValid))  // a full scan, but only for the violations that are listed
        for (uint32_t t = 0; t < tris.size(); ++t)
          if (tris[t][0] == v || tris[t][1] == v || tris[t][2] == v) ts.push_back(ctx.tid(t));
      std::sort(ts.begin(), ts.end());
      out.add(kValid, ts, {ctx.vid(v)},
              "the triangles around vertex " + ctx.vname(v) + " form more than one fan (bow-tie)");
    }
  std::sort(bowties.begin(), bowties.end());
  auto fans = open_fans(topo, bowties);
  for (std::size_t i = 0; i < bowties.size(); ++i) {
    const uint32_t v = bowties[i];
    std::size_t covered = 0;
    for (const auto& f : fans[i]) covered += f.size();
    if (covered == topo.degree(v)) {
      ok = fans_disjoint(ctx, v, std::move(fans[i]), out) && ok;
      continue;
    }
    ok = false;
    std::vector<uint32_t> ts;
    for (uint32_t t = 0; t < tris.size(); ++t)
      if (tris[t][0] == v || tris[t][1] == v || tris[t][2] == v) ts.push_back(ctx.tid(t));
    std::sort(ts.begin(), ts.end());
    out.add(kValid, ts, {ctx.vid(v)},
            "the triangles around vertex " + ctx.vname(v) +
                " form a closed fan and more triangles (overlap)");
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
