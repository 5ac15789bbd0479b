#include "properties/boundary.h"

#include <algorithm>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/input_points.h"

namespace circumspect::properties::detail {

std::vector<Cycle> trace_cycles(const Topology& topo) {
  // first_out(v) is v's boundary half-edge when it has one; at level manifold it has one at
  // most, so each boundary vertex starts or continues exactly one walk.
  const std::size_t V = topo.vertex_count();
  std::vector<uint8_t> done(V, 0);
  std::vector<Cycle> cycles;
  for (uint32_t v = 0; v < V; ++v) {
    uint32_t start = topo.first_out(v);
    if (start == kNone || !topo.is_boundary(start) || done[v]) continue;
    Cycle c;
    // The bound on the walk only guards against a broken premise.
    for (uint32_t h = start; c.halfedges.size() <= topo.halfedge_count();) {
      done[topo.origin(h)] = 1;
      c.vertices.push_back(topo.origin(h));
      c.halfedges.push_back(h);
      h = topo.first_out(topo.dest(h));
      if (h == start || h == kNone || !topo.is_boundary(h) || done[topo.origin(h)]) break;
    }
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

int simple_orientation(std::span<const Point> pts, const Cycle& cycle) {
  const auto& v = cycle.vertices;
  std::size_t m = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (lex_less(pts[v[i]], pts[v[m]])) m = i;
  std::size_t k = v.size();
  return oracle::orient2d(pts[v[(m + k - 1) % k]], pts[v[m]], pts[v[(m + 1) % k]]);
}

}  // namespace circumspect::properties::detail
