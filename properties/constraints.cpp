// constraints: each input segment is present in the mesh, whole or as a chain of exactly
// collinear subsegments — or, where a crossing split it, as a chain through vertices within
// the tolerance of oracle/exact_extra.h — and each of the mesh's own listed segments is an edge
// on such a chain.

#include "properties/constraints.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_set>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/checkers.h"
#include "properties/hull.h"
#include "properties/mesh_grid.h"
#include "properties/segment_index.h"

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

namespace {

// Where a point within tolerance of [a, b] (neither end) lies along a → b: its projection at or
// before a's (the head: within T of a itself), strictly between the ends, or at or past b's (the
// tail: within T of b). Crossings near a segment's end are taken at the nearby end of the other
// segment (a vertex a few ulps from a or b), which the chain then passes on the far side of the
// end: no projection can be at or before a's and at or past b's at once (a != b).
enum class Part { head, inside, tail };

Part part_of(const Point& a, const Point& b, const Point& p) {
  if (oracle::dot_sign(a, p, a, b) <= 0) return Part::head;
  if (oracle::dot_sign(p, b, a, b) <= 0) return Part::tail;
  return Part::inside;
}

// A mesh vertex other than the ends, in the tail: a chain there can only end.
bool in_tail(const Context& ctx, uint32_t v, uint32_t la, uint32_t lb, const Point& a,
             const Point& b) {
  return v != la && v != lb && part_of(a, b, ctx.lp(v)) == Part::tail;
}

// The neighbours of v that a chain from la toward b may take next, in the order to try them,
// last first: b, then vertices exactly on [a, b], then those within tolerance of it strictly
// between the ends, then those within tolerance in the head or the tail. Strictly between the
// ends or in the tail, a neighbour must be strictly further along a → b than v
// ((w - v)·(b - a) > 0, exact), and so must b unless v is in the tail. The head is entered only
// from la and the tail is left only to b: the ends of a chain may overshoot its segment's ends by
// at most T, and every move but those two is strictly forward, so no chain returns to a node
// (la is never a target). Local numbers; la or lb may be kNone (unused), and then no neighbour
// is that end.
std::vector<uint32_t> edge_moves(const Context& ctx, uint32_t v, uint32_t la, uint32_t lb,
                                 const Point& a, const Point& b) {
  const Topology& topo = *ctx.topology;
  const bool from_start = v == la, from_tail = in_tail(ctx, v, la, lb, a, b);
  std::vector<uint32_t> exact, near, ends;
  bool to_b = false;
  topo.for_each_out(v, [&](uint32_t h) {
    for (uint32_t w : {topo.dest(h), topo.apex(h)}) {
      if (w == la) continue;
      const Point& p = ctx.lp(w);
      if (w == lb) {
        to_b = to_b || from_tail || oracle::dot_sign(ctx.lp(v), p, a, b) > 0;
        continue;
      }
      if (from_tail) continue;
      const Part part = part_of(a, b, p);
      if (part == Part::head ? !from_start : oracle::dot_sign(ctx.lp(v), p, a, b) <= 0) continue;
      if (part == Part::inside && on_segment(a, b, p))
        exact.push_back(w);
      else if (oracle::within_tolerance(a, b, p))
        (part == Part::inside ? near : ends).push_back(w);
    }
  });
  // A neighbour is met twice (as a far end and as an apex).
  for (auto* list : {&exact, &near, &ends}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  std::vector<uint32_t> order = std::move(ends);
  order.insert(order.end(), near.begin(), near.end());
  order.insert(order.end(), exact.begin(), exact.end());
  if (to_b) order.push_back(lb);
  return order;
}

// Nodes of a search that are no mesh vertex: the location of an unused end of the segment.
constexpr uint32_t kStartPoint = kNone - 1, kEndPoint = kNone - 2;

// One step of a chain: along a mesh edge, or (piecewise tracing) across a gap.
struct Move {
  uint32_t to;
  bool gap;
};

// A chain found by a search, or why there is none.
struct ToleranceChain {
  std::vector<uint32_t> path;  // nodes a … b; empty when none was found
  std::vector<uint8_t> gap;    // gap[k]: path[k] → path[k+1] crosses a gap, not a mesh edge
  std::string failure;         // set when the search gave up or found an unacceptable chain
  uint32_t furthest = kNone;   // the vertex reached nearest b: where a missing one is named
};

// An input vertex off [a, b] may be on its chain where a crossing was taken at it: a triangulator
// may take a crossing that rounds within a few ulps of a segment's end at that end, and the
// crossing segment then bends through it. Such a vertex lies within tolerance of another input
// segment that is not on the line of [a, b] (of its own segment, when it is an end). A linear
// scan behind a box test: only such vertices, which only near-degenerate crossings make, get here.
bool at_another_segment(const Context& ctx, const Point& a, const Point& b, const Point& p) {
  const auto& pts = ctx.input.points;
  for (const Segment& s : ctx.input.segments) {
    if (s[0] >= pts.size() || s[1] >= pts.size()) continue;
    const Point &c = pts[s[0]], &d = pts[s[1]];
    if (c == d) continue;
    if (oracle::orient2d(a, b, c) == 0 && oracle::orient2d(a, b, d) == 0) continue;
    const double m = std::max({std::abs(c.x), std::abs(c.y), std::abs(d.x), std::abs(d.y)});
    const Point lo{std::min(c.x, d.x), std::min(c.y, d.y)};
    const Point hi{std::max(c.x, d.x), std::max(c.y, d.y)};
    if (in_widened_box(lo, hi, m, p) && oracle::within_tolerance(c, d, p)) return true;
  }
  return false;
}

// Depth first from `start` to `end` over moves(node) (popped from the back), a move taken only
// when passable(from, move). moves() depends on the node alone, so a node from which the end
// cannot be reached is remembered and expanded once: the search costs the degrees of the
// vertices near the segment (a handful: T is tiny), at most kBudget steps. Several tiny edges
// near a Steiner point may all be within tolerance, so a greedy walk could take a wrong one; the
// search backtracks instead. A chain that leaves the segment must pass a Steiner point, or leave
// it only through input vertices at crossings (at_another_segment): only a piece bent at a
// crossing may pass an input vertex off the segment.
template <class Moves, class Passable>
ToleranceChain search_chain(const Context& ctx, uint32_t start, uint32_t end, const Point& a,
                            const Point& b, Moves moves, Passable passable,
                            bool forbid_unexplained = false) {
  constexpr std::size_t kBudget = 1 << 16;
  const std::size_t input_points = ctx.input.points.size();
  // An input vertex off [a, b] at no other segment: allowed only on a chain through a Steiner
  // point (checked when a chain is found); the second search never takes one.
  auto unexplained = [&](uint32_t v) {
    return v < kEndPoint && ctx.vid(v) < input_points && !on_segment(a, b, ctx.lp(v)) &&
           !at_another_segment(ctx, a, b, ctx.lp(v));
  };
  ToleranceChain result;
  result.furthest = start < kStartPoint ? start : kNone;
  std::unordered_set<uint32_t> dead;
  std::vector<uint32_t> path = {start};
  std::vector<uint8_t> gaps;
  std::vector<std::vector<Move>> pending = {moves(start)};
  std::size_t steps = 0;
  while (!path.empty() && path.back() != end) {
    if (pending.back().empty()) {
      dead.insert(path.back());
      path.pop_back();
      pending.pop_back();
      if (!gaps.empty()) gaps.pop_back();
      continue;
    }
    const Move m = pending.back().back();
    pending.back().pop_back();
    if (dead.count(m.to)) continue;
    if (++steps > kBudget) {
      result.failure = "no chain found within the search budget of " + std::to_string(kBudget) +
                       " steps";
      return result;
    }
    if (!passable(path.back(), m) || (forbid_unexplained && unexplained(m.to))) continue;
    if (m.to < kEndPoint && (result.furthest == kNone ||
                             oracle::dot_sign(ctx.lp(result.furthest), ctx.lp(m.to), a, b) > 0))
      result.furthest = m.to;
    path.push_back(m.to);
    gaps.push_back(m.gap);
    pending.push_back(m.to == end ? std::vector<Move>{} : moves(m.to));
  }
  if (path.empty()) return result;
  const std::size_t n = ctx.input.points.size();
  bool steiner = false, off = false;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const uint32_t v = path[k];
    if (ctx.vid(v) >= n)
      steiner = true;
    else if (unexplained(v))
      off = true;
  }
  if (off && !steiner) {
    // The first chain found is not acceptable; another may be, without such vertices (the
    // dead-end memory above is only valid for one rule, hence a second search).
    if (!forbid_unexplained) {
      ToleranceChain again = search_chain(ctx, start, end, a, b, moves, passable, true);
      if (!again.path.empty()) return again;
    }
    result.failure = "the only chain near it leaves it through input vertices alone, at no "
                     "crossing (no Steiner point bent it, and no other segment passes within "
                     "tolerance of them)";
    return result;
  }
  result.path = std::move(path);
  result.gap = std::move(gaps);
  return result;
}

// A chain a = v0 … vk = b of mesh edges that moves strictly toward b whose inner vertices lie
// on [a, b] or within tolerance of it (constraints.h).
ToleranceChain tolerance_chain(const Context& ctx, uint32_t la, uint32_t lb, const Point& a,
                               const Point& b) {
  auto moves = [&](uint32_t v) {
    std::vector<Move> out;
    for (uint32_t w : edge_moves(ctx, v, la, lb, a, b)) out.push_back({w, false});
    return out;
  };
  return search_chain(ctx, la, lb, a, b, moves, [](uint32_t, const Move&) { return true; });
}

// False only when p is certainly farther than T from the line through a and b: the rounded
// cross product (b - a) × (p - a) exceeds its rounding error (at most 4 roundings of 2^-53 on
// each product, bounded by 2^-49 of their sum) plus twice tolerance_reach ≥ 2T times
// |dx| + |dy| ≥ |b - a|. Only applied where every difference is zero or between 2^-400 and
// 2^400 and the reach is at least 2^-600, so no product overflows or leaves the normal range.
bool maybe_near_line(const Point& a, const Point& b, const Point& p) {
  const double ux = b.x - a.x, uy = b.y - a.y, wx = p.x - a.x, wy = p.y - a.y;
  const double r = tolerance_reach(std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x),
                                             std::abs(b.y), std::abs(p.x), std::abs(p.y)}));
  auto tame = [](double d) {
    const double m = std::abs(d);
    return m == 0 || (m >= 0x1p-400 && m <= 0x1p400);
  };
  if (!tame(ux) || !tame(uy) || !tame(wx) || !tame(wy) || r < 0x1p-600) return true;
  const double cross = ux * wy - uy * wx;
  const double error = 0x1p-49 * (std::abs(ux * wy) + std::abs(uy * wx));
  return std::abs(cross) <= error + 2 * r * (std::abs(ux) + std::abs(uy));
}

// touches_interior through the grid: only the triangles whose box may meet [p, q] are tested.
bool touches_interior(const Context& ctx, const MeshGrid& grid, const Point& p, const Point& q) {
  const double m = std::max({std::abs(p.x), std::abs(p.y), std::abs(q.x), std::abs(q.y)});
  for (uint32_t t : grid.triangles_near(p, q, tolerance_reach(m))) {
    const Triangle& tri = ctx.ltriangles()[t];
    if (meets_open_triangle(p, q, ctx.lp(tri[0]), ctx.lp(tri[1]), ctx.lp(tri[2]))) return true;
  }
  return false;
}

// The used mesh vertices within tolerance of [a, b] (exactly on it included) but for a's: `along`
// those strictly between the ends and b itself, sorted along a → b (ties by number); `head` and
// `tail` those in the head and the tail (part_of); `close` those of `along` within tolerance for
// their own size (oracle::within_own_tolerance), in the same order. A cheap floating-point filter
// drops the vertices far from the segment's line before the exact test (below).
struct Nearby {
  std::vector<uint32_t> head, along, tail, close;
};

Nearby vertices_along(const Context& ctx, const MeshGrid& grid, const Point& a, const Point& b,
                      uint32_t la, uint32_t lb) {
  const double m = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
  const Point lo{std::min(a.x, b.x), std::min(a.y, b.y)}, hi{std::max(a.x, b.x), std::max(a.y, b.y)};
  Nearby found;
  for (uint32_t v : grid.vertices_near(a, b, 2 * tolerance_reach(m))) {
    const Point& p = ctx.lp(v);
    if (v == la || !in_widened_box(lo, hi, m, p) || !maybe_near_line(a, b, p)) continue;
    if (!oracle::within_tolerance(a, b, p)) continue;
    const Part part = v == lb ? Part::inside : part_of(a, b, p);
    (part == Part::head ? found.head : part == Part::tail ? found.tail : found.along).push_back(v);
  }
  std::sort(found.along.begin(), found.along.end(), [&](uint32_t u, uint32_t w) {
    const int d = oracle::dot_sign(ctx.lp(u), ctx.lp(w), a, b);
    return d > 0 || (d == 0 && u < w);
  });
  for (uint32_t v : found.along)
    if (oracle::within_own_tolerance(a, b, ctx.lp(v))) found.close.push_back(v);
  return found;
}

// Piecewise tracing (constraints.h): mesh edges as tolerance_chain's, and from every node a gap
// to the nearest vertices of `along` strictly further along (all equally near ones), or to b's
// location when b is unused and none is left; a gap is passable when it meets no triangle's
// interior. The ends may overshoot as edges do (edge_moves): from the start a gap to any head
// vertex, from a node with no vertex strictly between it and b a gap to any tail vertex, and
// from a tail vertex a gap to b only. Tried after the edges, so an edge is always preferred to a
// gap over it, and the overshooting gaps last.
ToleranceChain piecewise_chain(const Context& ctx, const MeshGrid& grid, uint32_t la,
                               uint32_t lb, const Point& a, const Point& b) {
  const Nearby nearby = vertices_along(ctx, grid, a, b, la, lb);
  const std::vector<uint32_t>& along = nearby.along;
  const uint32_t start = la != kNone ? la : kStartPoint, end = lb != kNone ? lb : kEndPoint;
  auto at = [&](uint32_t v) -> const Point& {
    return v == kStartPoint ? a : v == kEndPoint ? b : ctx.lp(v);
  };
  auto moves = [&](uint32_t v) {
    std::vector<Move> out;
    const bool mesh_vertex = v < kEndPoint;
    if (mesh_vertex && in_tail(ctx, v, la, lb, a, b)) {
      out.push_back({end, true});
      for (uint32_t w : edge_moves(ctx, v, la, lb, a, b)) out.push_back({w, false});
      return out;
    }
    const Point& p = at(v);
    auto ahead = [&](uint32_t w) { return oracle::dot_sign(p, ctx.lp(w), a, b) <= 0; };
    auto next = std::partition_point(along.begin(), along.end(), ahead);
    if (next == along.end() || *next == lb)
      for (uint32_t w : nearby.tail) out.push_back({w, true});
    if (v == start)
      for (uint32_t w : nearby.head) out.push_back({w, true});
    // Gaps: to the end, and to the next few vertices along (not only the nearest: a stray
    // vertex within tolerance, far off the segment for its own size, must not block the way),
    // and to the next few of those close to it for their own size: a large segment's T may
    // admit a whole cluster of tiny vertices, the nearest of which all lie off it, and the way
    // on goes through the one on it. Any gap is passable only if it meets no triangle's
    // interior, whichever vertices it skips. Moves are taken from the back: the farthest gap is
    // pushed first, so the nearest close one is tried first, and edges (pushed last) before any
    // gap.
    constexpr int kGapTargets = 8;
    auto gaps_from = [&](auto first, auto last) {
      std::vector<Move> gaps;
      int targets = 0;
      for (auto it = first; it != last && *it != lb; ++it) {
        const bool tied = oracle::dot_sign(ctx.lp(*first), ctx.lp(*it), a, b) == 0;
        if (!tied && targets >= kGapTargets) break;
        gaps.push_back({*it, true});
        ++targets;
      }
      return gaps;
    };
    const std::vector<Move> gaps = gaps_from(next, along.end());
    const std::vector<Move> close = gaps_from(
        std::partition_point(nearby.close.begin(), nearby.close.end(), ahead),
        nearby.close.end());
    out.push_back({end, true});
    out.insert(out.end(), gaps.rbegin(), gaps.rend());
    out.insert(out.end(), close.rbegin(), close.rend());
    if (mesh_vertex)
      for (uint32_t w : edge_moves(ctx, v, la, lb, a, b)) out.push_back({w, false});
    return out;
  };
  auto passable = [&](uint32_t v, const Move& m) {
    return !m.gap || !touches_interior(ctx, grid, at(v), at(m.to));
  };
  return search_chain(ctx, start, end, a, b, moves, passable);
}

// Adds a found chain's mesh edges (not its gaps) to `chains`, and its vertices that lie only
// within tolerance of [a, b]; whether there were any.
bool record(ConstraintChains& chains, const Context& ctx, const ToleranceChain& found,
            const Point& a, const Point& b) {
  bool tolerance = false;
  for (std::size_t k = 0; k + 1 < found.path.size(); ++k) {
    if (!found.gap[k]) chains.edges.push_back(edge_key(found.path[k], found.path[k + 1]));
    if (k > 0 && !on_segment(a, b, ctx.lp(found.path[k]))) {
      chains.tolerance_vertices.push_back(found.path[k]);
      tolerance = true;
    }
  }
  return tolerance;
}

// Notes how many vertices the tolerance admitted, and on which segments.
void note_tolerance(Context& ctx, const ConstraintChains& chains) {
  if (chains.tolerance_segments.empty()) return;
  const std::size_t n = ctx.input.points.size();
  std::size_t steiner = 0;
  for (uint32_t v : chains.tolerance_vertices) steiner += ctx.vid(v) >= n;
  const std::size_t input = chains.tolerance_vertices.size() - steiner;
  std::string list;
  for (std::size_t k = 0; k < chains.tolerance_segments.size(); ++k) {
    if (k == 10) {
      list += ", …";
      break;
    }
    list += (k ? ", " : "") + ctx.num(chains.tolerance_segments[k]);
  }
  ctx.notes.push_back(
      "constraints: " + std::to_string(steiner) + " Steiner points" +
      (input ? " and " + std::to_string(input) + " input vertices" : std::string()) +
      " accepted within tolerance of their segments (" +
      (chains.tolerance_segments.size() == 1 ? "segment " : "segments ") + list + "; " +
      std::string(oracle::kToleranceText) + ")");
}

}  // namespace

// The mesh's own listed segments that are edges and lie on an input segment (both ends on it or
// within tolerance of it) but that no traced chain took: nearly parallel segments within
// tolerance of each other can each be traced along the other's pieces, leaving a piece of one
// on no chain. Such an edge is a constraint edge like a chain's (exempt from the Delaunay test,
// a boundary `domain` accepts). Adds them to chains.edges (sorted on entry); returns how many.
std::size_t add_listed_edges(const Context& ctx, ConstraintChains& chains) {
  const std::size_t V = ctx.mesh.vertices.size();
  const Topology& topo = *ctx.topology;
  std::optional<SegmentIndex> index;
  std::vector<uint64_t> added;
  for (auto [u, v] : ctx.mesh.segments) {
    if (u >= V || v >= V) continue;
    const uint32_t lu = ctx.local->local_of[u], lv = ctx.local->local_of[v];
    if (lu == kNone || lv == kNone || (topo.find(lu, lv) == kNone && topo.find(lv, lu) == kNone))
      continue;
    const uint64_t key = edge_key(lu, lv);
    if (std::binary_search(chains.edges.begin(), chains.edges.end(), key)) continue;
    if (!index) index.emplace(ctx.input, ctx.points.rep);
    const Point &pu = ctx.at(u), &pv = ctx.at(v);
    for (uint32_t s : index->within(pu)) {
      const auto [i, j] = ctx.input.segments[s];
      if (oracle::within_tolerance(ctx.input.points[i], ctx.input.points[j], pv)) {
        added.push_back(key);
        break;
      }
    }
  }
  chains.edges.insert(chains.edges.end(), added.begin(), added.end());
  return added.size();
}

std::vector<MissingSegment> trace_constraints(Context& ctx) {
  std::vector<MissingSegment> missing;
  ConstraintChains chains;
  std::optional<MeshGrid> grid;  // built for the first segment traced in pieces
  std::size_t piecewise = 0;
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
    // The exact rule first: a chain of exactly collinear subsegments.
    Along along(pa, pb);
    std::vector<uint64_t> chain;
    uint32_t v = la;
    while (v != kNone && v != lb) {
      uint32_t w = step(ctx, v, pa, pb, along);
      if (w == kNone) break;
      chain.push_back(edge_key(v, w));
      v = w;
    }
    if (v != kNone && v == lb) {
      chains.edges.insert(chains.edges.end(), chain.begin(), chain.end());
      continue;
    }
    // Then the tolerance, which only a segment split at a crossing needs.
    ToleranceChain bent;
    if (la != kNone && lb != kNone) bent = tolerance_chain(ctx, la, lb, pa, pb);
    if (!bent.path.empty()) {
      record(chains, ctx, bent, pa, pb);
      chains.tolerance_segments.push_back(s);
      continue;
    }
    // Then in pieces, which only a segment partly in a hole or the carved exterior needs.
    if (!grid) grid.emplace(ctx.lpoints(), ctx.ltriangles());
    ToleranceChain pieces = piecewise_chain(ctx, *grid, la, lb, pa, pb);
    if (!pieces.path.empty()) {
      if (record(chains, ctx, pieces, pa, pb)) chains.tolerance_segments.push_back(s);
      ++piecewise;
      continue;
    }
    if (!touches_interior(ctx, pa, pb)) continue;  // in a hole: not required
    // The searches explore what the exact walk did and more: name the gap where the piecewise
    // one, which explores the most, got furthest.
    uint32_t at = bent.furthest != kNone ? bent.furthest : v;
    if (pieces.furthest != kNone &&
        (at == kNone || oracle::dot_sign(ctx.lp(at), ctx.lp(pieces.furthest), pa, pb) > 0))
      at = pieces.furthest;
    MissingSegment m = diagnose(ctx, s, at, a, b, pb);
    const std::string& failure = !bent.failure.empty() ? bent.failure : pieces.failure;
    if (!failure.empty())
      m.reason = "segment " + ctx.num(s) + " (" + ctx.num(a) + ", " + ctx.num(b) +
                 ") is missing: " + failure;
    missing.push_back(std::move(m));
  }
  auto sort_unique = [](auto& list) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  };
  sort_unique(chains.edges);
  const std::size_t listed = add_listed_edges(ctx, chains);
  if (listed) sort_unique(chains.edges);
  sort_unique(chains.tolerance_vertices);
  note_tolerance(ctx, chains);
  if (listed)
    ctx.notes.push_back("constraints: " + std::to_string(listed) +
                        " of the mesh's listed segments are on no traced chain but have both "
                        "ends within tolerance of one input segment (" +
                        std::string(oracle::kToleranceText) +
                        "), and count as constraint edges");
  if (piecewise)
    ctx.notes.push_back("constraints: " + std::to_string(piecewise) +
                        " segments present only in pieces, the gaps between them meeting no "
                        "triangle's interior (in holes or the carved exterior, which domain "
                        "checks)");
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
