#include "properties/boundary.h"

#include <algorithm>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/input_points.h"

namespace circumspect::properties::detail {

std::vector<Cycle> trace_cycles(const Topology& topo) {
  // first_out(c) is copy c's boundary half-edge when it has one; at level manifold (split
  // vertices included: each copy has a single fan) it has one at most, so each boundary copy
  // starts or continues exactly one walk. A cycle continues at the copy its last edge ends at,
  // which is the fan that edge's triangle belongs to.
  const std::size_t V = topo.vertex_count();
  std::vector<uint8_t> done(V, 0);
  std::vector<Cycle> cycles;
  for (uint32_t v = 0; v < V; ++v) {
    uint32_t start = topo.first_out(v);
    if (start == kNone || !topo.is_boundary(start) || done[v]) continue;
    Cycle c;
    // The bound on the walk only guards against a broken premise.
    for (uint32_t h = start; c.halfedges.size() <= topo.halfedge_count();) {
      done[topo.corner(h)] = 1;
      c.vertices.push_back(topo.origin(h));
      c.halfedges.push_back(h);
      h = topo.first_out(topo.corner_dest(h));
      if (h == start || h == kNone || !topo.is_boundary(h) || done[topo.corner(h)]) break;
    }
    // Start at a vertex that is not split, when there is one (context.h).
    std::size_t first = 0;
    while (first < c.vertices.size() && topo.is_split(c.vertices[first])) ++first;
    if (first < c.vertices.size()) {
      std::rotate(c.vertices.begin(), c.vertices.begin() + first, c.vertices.end());
      std::rotate(c.halfedges.begin(), c.halfedges.begin() + first, c.halfedges.end());
    }
    c.apex = topo.apex(c.halfedges[0]);
    cycles.push_back(std::move(c));
  }
  return cycles;
}

namespace {

// Direction of a → b in [0, π) ("upper") or [π, 2π) ("lower"); exact (comparisons only).
bool upper(const Point& a, const Point& b) { return b.y > a.y || (b.y == a.y && b.x > a.x); }

}  // namespace

std::optional<CycleDefect> convex_once(std::span<const Point> pts, const Cycle& cycle) {
  const auto& v = cycle.vertices;
  const std::size_t k = v.size();
  if (k < 3) return CycleDefect{v.empty() ? 0 : v[0], "boundary cycle shorter than 3, at vertex"};
  int revolutions = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const Point& a = pts[v[(i + k - 1) % k]];
    const Point& b = pts[v[i]];
    const Point& c = pts[v[(i + 1) % k]];
    int turn = oracle::orient2d(a, b, c);
    if (turn < 0) return CycleDefect{v[i], "boundary turns right (reflex) at vertex"};
    if (turn == 0 && oracle::dot_sign(a, b, b, c) <= 0)
      return CycleDefect{v[i], "boundary folds back at vertex"};
    if (!upper(a, b) && upper(b, c)) ++revolutions;
  }
  if (revolutions != 1)
    return CycleDefect{v[0], "boundary winds " + std::to_string(revolutions) +
                                 " times around (overlapping triangles) from vertex"};
  return std::nullopt;
}

namespace {

struct Box {
  double xmin, xmax, ymin, ymax;
  CycleEdge edge;
};

bool consecutive(const std::vector<Cycle>& cycles, const CycleEdge& e, const CycleEdge& f) {
  if (e.cycle != f.cycle) return false;
  std::size_t k = cycles[e.cycle].vertices.size();
  return (e.index + 1) % k == f.index || (f.index + 1) % k == e.index;
}

// Consecutive edges a→b, b→c meet beyond b exactly when they are collinear and c turns back.
bool folds(const Point& a, const Point& b, const Point& c) {
  return oracle::orient2d(a, b, c) == 0 && oracle::dot_sign(a, b, b, c) < 0;
}

bool touch(std::span<const Point> pts, const std::vector<Cycle>& cycles, const CycleEdge& e,
           const CycleEdge& f) {
  auto ends = [&](const CycleEdge& x) {
    const auto& v = cycles[x.cycle].vertices;
    return std::pair<uint32_t, uint32_t>{v[x.index], v[(x.index + 1) % v.size()]};
  };
  auto [p, q] = ends(e);
  auto [r, s] = ends(f);
  if (consecutive(cycles, e, f)) {
    if (q == r) return folds(pts[p], pts[q], pts[s]);
    return folds(pts[r], pts[s], pts[q]);  // s == p
  }
  // Non-consecutive edges with a common end: only at a split vertex (fans of kept regions
  // touching there; every other vertex is on one cycle once). They meet beyond it exactly when
  // they run along one ray from it. Both ends common would be two edges on one segment.
  const bool pr = p == r, ps = p == s, qr = q == r, qs = q == s;
  if (pr + ps + qr + qs > 1) return true;
  if (pr + ps + qr + qs == 1) {
    const uint32_t o = pr || ps ? p : q, x = pr || ps ? q : p, y = pr || qr ? s : r;
    return oracle::orient2d(pts[o], pts[x], pts[y]) == 0 &&
           oracle::dot_sign(pts[o], pts[x], pts[o], pts[y]) > 0;
  }
  return oracle::segments_intersect(pts[p], pts[q], pts[r], pts[s]);
}

}  // namespace

std::optional<std::pair<CycleEdge, CycleEdge>> first_contact(std::span<const Point> pts,
                                                             const std::vector<Cycle>& cycles) {
  std::vector<Box> boxes;
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    const auto& v = cycles[c].vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Point& a = pts[v[i]];
      const Point& b = pts[v[(i + 1) % v.size()]];
      boxes.push_back(
          {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y), {c, i}});
    }
  }
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.xmin < b.xmin; });
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size() && boxes[j].xmin <= boxes[i].xmax; ++j) {
      if (boxes[j].ymin > boxes[i].ymax || boxes[i].ymin > boxes[j].ymax) continue;
      if (touch(pts, cycles, boxes[i].edge, boxes[j].edge))
        return std::pair{boxes[i].edge, boxes[j].edge};
    }
  return std::nullopt;
}

namespace {

// Exact crossing rule over the closed polygon point(0), …, point(k−1).
template <class PointAt>
int winding_of(std::size_t k, PointAt point, const Point& p, bool& on) {
  on = false;
  int w = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const Point& a = point(i);
    const Point& b = point((i + 1) % k);
    int o = oracle::orient2d(a, b, p);
    if (o == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
        std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y)) {
      on = true;
      return 0;
    }
    // An upward edge with p strictly left counts +1, a downward one with p strictly right −1;
    // half-open in y, so a vertex at p's height is counted once.
    if (a.y <= p.y) {
      if (b.y > p.y && o > 0) ++w;
    } else if (b.y <= p.y && o < 0) {
      --w;
    }
  }
  return w;
}

}  // namespace

int winding(std::span<const Point> pts, const Cycle& cycle, const Point& p, bool& on_cycle) {
  const auto& v = cycle.vertices;
  return winding_of(
      v.size(), [&](std::size_t i) -> const Point& { return pts[v[i]]; }, p, on_cycle);
}

int winding(std::span<const Point> polygon, const Point& p, bool& on_polygon) {
  return winding_of(
      polygon.size(), [&](std::size_t i) -> const Point& { return polygon[i]; }, p, on_polygon);
}

int winding_beside(std::span<const Point> pts, const Cycle& cycle, const Cycle& beside) {
  const Point& v = pts[beside.vertices[0]];
  const Point& u = pts[beside.vertices[1 % beside.vertices.size()]];
  const Point& w = pts[beside.apex];
  // p = v + ε(u − v) + ε²(w − v): orient2d(a, b, ·) is affine, so orient2d(a, b, p) =
  // o(v) + ε(o(u) − o(v)) + ε²(o(w) − o(v)), whose sign for small ε is that of the first nonzero
  // of o(v), o(u), o(w); never all zero, as v, u, w are not collinear. Likewise p.y − a.y.
  auto cmp = [](double x, double y) { return x < y ? -1 : x > y ? 1 : 0; };
  auto above = [&](const Point& a) {  // sign of p.y − a.y
    if (int c = cmp(v.y, a.y)) return c;
    if (int c = cmp(u.y, v.y)) return c;
    return cmp(w.y, v.y);
  };
  auto side = [&](const Point& a, const Point& b) {  // sign of orient2d(a, b, p)
    if (int o = oracle::orient2d(a, b, v)) return o;
    if (int o = oracle::orient2d(a, b, u)) return o;
    return oracle::orient2d(a, b, w);
  };
  const auto& c = cycle.vertices;
  int wn = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Point& a = pts[c[i]];
    const Point& b = pts[c[(i + 1) % c.size()]];
    // The crossing rule of winding_of; p is on no edge and at no vertex's height.
    if (above(a) > 0) {
      if (above(b) < 0 && side(a, b) > 0) ++wn;
    } else if (above(b) > 0 && side(a, b) < 0) {
      --wn;
    }
  }
  return wn;
}

int simple_orientation(std::span<const Point> pts, const Cycle& cycle) {
  // Just left of a counter-clockwise simple cycle is inside it (winding 1), just left of a
  // clockwise one outside (0). Exact at every vertex, split ones included.
  return winding_beside(pts, cycle, cycle) == 1 ? 1 : -1;
}

}  // namespace circumspect::properties::detail
