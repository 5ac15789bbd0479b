// bowyer-watson: incremental Delaunay triangulation by cavity re-triangulation.
//
// Data structure. Triangles in one array, each with three vertex indices (counter-clockwise)
// and three neighbour links; n[i] is the neighbour across the edge (v[i+1], v[i+2]) opposite
// v[i]. A link is 4·triangle + the index of the same edge in the neighbour, so crossing an edge
// needs no search. Outside the convex hull every hull edge has a GHOST triangle whose third
// vertex is the infinite vertex `inf_`: a ghost (a, b, inf) has its hull edge a→b with the
// outside on the left of a→b, the real triangle across it has b→a with the inside on its left.
// With the ghosts every triangle has three neighbours and the hull needs no special case.
//
// Invariant between insertions: the real triangles are a Delaunay triangulation of the
// distinct points inserted so far (every interior edge locally Delaunay, not strictly), they
// cover the convex hull, and every inserted point on the hull boundary is a vertex.
//
// Insertion of p: walk to a triangle that conflicts with p, grow the conflict region (the
// CAVITY) through neighbours, and replace it by the star of p over the cavity's boundary. A
// real triangle conflicts when p is strictly inside its circumcircle; a ghost conflicts when p
// is strictly outside its hull edge, or on that edge's line strictly inside the segment (the
// limit of the circumcircles of triangles on that edge). With those rules the cavity is a
// topological disk whose boundary p sees strictly (so every new triangle is strictly CCW) and
// no old vertex is inside it: the lifted picture is a convex hull facet-visibility region.
// The code does not assume this; it checks the boundary's shape and throws if a kernel that is
// not exact (Naive) breaks it, rather than link an inconsistent mesh.

#include "impl/bowyer_watson/bowyer_watson.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "impl/bowyer_watson/brio.h"
#include "predicates/kernel.h"

namespace circumspect::impl {
namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
constexpr uint32_t kNext[3] = {1, 2, 0};
constexpr uint32_t kPrev[3] = {2, 0, 1};
constexpr uint32_t kMod3[5] = {0, 1, 2, 0, 1};
// Links keep 2 bits for the edge index and triangles number below 2·points + 2.
constexpr std::size_t kMaxPoints = std::size_t{1} << bowyer_watson_detail::kIndexBits;
constexpr uint64_t kOrderSeed = 0x5eed'b0e7'0a75'0001ULL;

constexpr uint32_t make_link(uint32_t tri, uint32_t edge) { return tri << 2 | edge; }
constexpr uint32_t link_tri(uint32_t link) { return link >> 2; }
constexpr uint32_t link_edge(uint32_t link) { return link & 3; }

// Marks of the cavity search, in the two top bits of v[0] (vertex indices stay below 2^29).
// Both are clear outside carve()/relink(): cavity triangles are rewritten, and the triangles
// tested out are exactly the outer sides of the boundary edges, cleared while re-linking.
constexpr uint32_t kInCavity = 1u << 31, kTestedOut = 1u << 30, kVertexMask = kTestedOut - 1;

// 24 bytes: small, since touching fresh memory (page faults) is a large share of the run time.
struct Tri {
  std::array<uint32_t, 3> v;  // counter-clockwise; a ghost holds inf_ once
  std::array<uint32_t, 3> n;  // n[i]: link to the neighbour across (v[i+1], v[i+2])
};

// A cavity boundary edge u→w (the cavity on its left) and the link from the cavity side to the
// triangle outside it.
struct BoundaryEdge {
  uint32_t u, w, outside;
};

// One open triangle of the depth-first cavity search: `left` of its edges remain, starting at
// `next`. Visiting edges in counter-clockwise order, depth first, emits the boundary edges in
// counter-clockwise order around the cavity (its dual graph is a tree: no vertex inside).
struct Frame {
  uint32_t tri, next, left;
};

template <class K>
class Triangulation {
 public:
  explicit Triangulation(std::vector<Point> points)
      : pts_(std::move(points)), inf_(static_cast<uint32_t>(pts_.size())) {
    tris_.reserve(2 * pts_.size() + 2);
  }

  // a, b, c counter-clockwise: the first triangle and its three ghosts, linked edge by edge.
  void start(uint32_t a, uint32_t b, uint32_t c) {
    tris_.clear();
    tris_.push_back(Tri{{a, b, c}, {}});
    tris_.push_back(Tri{{c, b, inf_}, {}});
    tris_.push_back(Tri{{a, c, inf_}, {}});
    tris_.push_back(Tri{{b, a, inf_}, {}});
    for (uint32_t t = 0; t < 4; ++t)
      for (uint32_t i = 0; i < 3; ++i)
        for (uint32_t s = 0; s < 4; ++s)
          for (uint32_t j = 0; j < 3; ++j)
            if (tris_[t].v[kNext[i]] == tris_[s].v[kPrev[j]] &&
                tris_[t].v[kPrev[i]] == tris_[s].v[kNext[j]])
              tris_[t].n[i] = make_link(s, j);
    last_ = 0;
  }

  // Inserts point q (input point `input_index`, named in error messages); returns the vertex it
  // duplicates (equal coordinates), or kNone.
  uint32_t insert(uint32_t q, uint64_t input_index) {
    insertion_ = q;
    input_index_ = input_index;
    const Point& p = pts_[q];
    const uint32_t seed = locate(q);
    if (seed >= tris_.size()) return seed - static_cast<uint32_t>(tris_.size());
    carve(seed, p);
    relink(q);
    return kNone;
  }

  const std::vector<Tri>& triangles() const { return tris_; }
  const Point& point(uint32_t v) const { return pts_[v]; }
  uint32_t infinite() const { return inf_; }

 private:
  static uint32_t ghost_slot(const Tri& t, uint32_t inf) {
    return t.v[0] == inf ? 0 : t.v[1] == inf ? 1 : t.v[2] == inf ? 2 : 3;
  }

  // Deterministic pseudo-random rotation of the first edge a walk step tests (a "stochastic"
  // visibility walk, as in CGAL): it spreads the choice without any effect on the result.
  uint32_t next_rotation() {
    rng_ = rng_ * 1664525u + 1013904223u;
    return static_cast<uint32_t>((uint64_t{rng_} * 3) >> 32);
  }

  [[noreturn]] void fail(const char* what, const std::string& detail = "") const {
    throw std::runtime_error(std::string("bowyer-watson: ") + what +
                             " while inserting input point " + std::to_string(input_index_) +
                             " (number " + std::to_string(insertion_) + " in the insertion order)" +
                             (detail.empty() ? "" : ": " + detail));
  }

  // Visibility walk from the last triangle made. Returns a triangle in conflict with point q
  // (real: q is in its closed interior and not a vertex; ghost: q strictly outside its hull
  // edge), or tris_.size() + v when q has the coordinates of vertex v.
  //
  // A step moves only across an edge that q is strictly beyond. In a Delaunay triangulation no
  // sequence of such steps returns to a triangle, whatever edge each step tests first: the power
  // of q with respect to the current triangle's circumcircle never increases across a locally
  // Delaunay edge, and steps that keep it equal stay among triangles of one circle, a
  // triangulated convex polygon whose dual graph is a tree (a closed walk in a tree would cross
  // some edge both ways). So a walk visits each triangle at most once and the budget below is
  // never reached with an exact kernel.
  uint32_t locate(uint32_t q) {
    const Point& p = pts_[q];
    const std::size_t budget = tris_.size() + 16;
    uint32_t t = last_, from = kNone;
    for (std::size_t step = 0;; ++step) {
      if (step > budget)
        fail("the point-location walk ran out of its step budget",
             std::to_string(budget) + " steps");
      const Tri& tri = tris_[t];
      const uint32_t g = ghost_slot(tri, inf_);
      if (g != 3) {
        // Entered across its hull edge: q is strictly outside that edge.
        if (from != kNone) return t;
        if (K::orient2d(pts_[tri.v[kNext[g]]], pts_[tri.v[kPrev[g]]], p) > 0) return t;
        from = t;
        t = link_tri(tri.n[g]);
        continue;
      }
      const uint32_t r = next_rotation();
      bool moved = false;
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t i = kMod3[r + k];
        const uint32_t nb = link_tri(tri.n[i]);
        if (nb == from) continue;  // q is strictly on this side of the edge just crossed
        if (K::orient2d(pts_[tri.v[kNext[i]]], pts_[tri.v[kPrev[i]]], p) < 0) {
          from = t;
          t = nb;
          moved = true;
          break;
        }
      }
      if (moved) continue;
      // q is in the closed triangle; if it equals a point of the triangulation, that point is a
      // vertex of every closed triangle containing it, this one included.
      for (uint32_t i = 0; i < 3; ++i)
        if (pts_[tri.v[i]] == p) return static_cast<uint32_t>(tris_.size()) + tri.v[i];
      return t;
    }
  }

  bool in_conflict(const Tri& tri, const Point& p) const {
    const uint32_t g = ghost_slot(tri, inf_);
    if (g == 3) return K::incircle(pts_[tri.v[0]], pts_[tri.v[1]], pts_[tri.v[2]], p) > 0;
    const Point& a = pts_[tri.v[kNext[g]]];
    const Point& b = pts_[tri.v[kPrev[g]]];
    const int side = K::orient2d(a, b, p);
    if (side != 0) return side > 0;
    // On the hull edge's line: in conflict only strictly inside the segment, where the real
    // triangle across the edge conflicts too (q on its edge is inside its circumcircle). On the
    // extension beyond a or b it must not: the hull edge stays, and the ghost of the next,
    // turning hull edge (which q is strictly outside) opens the cavity instead.
    // Collinear, so betweenness along one axis is betweenness on the segment.
    if (a.x != b.x) return (a.x < p.x && p.x < b.x) || (b.x < p.x && p.x < a.x);
    return (a.y < p.y && p.y < b.y) || (b.y < p.y && p.y < a.y);
  }

  // Depth-first search of the cavity from `seed` (known to conflict); fills cavity_ and, in
  // counter-clockwise order, boundary_. Each triangle enters the cavity at most once (mark),
  // so the search ends after at most 3·tris_.size() edge visits.
  void carve(uint32_t seed, const Point& p) {
    cavity_.clear();
    boundary_.clear();
    stack_.clear();
    tris_[seed].v[0] |= kInCavity;
    cavity_.push_back(seed);
    stack_.push_back({seed, 0, 3});
    while (!stack_.empty()) {
      Frame& f = stack_.back();
      if (f.left == 0) {
        stack_.pop_back();
        continue;
      }
      const uint32_t t = f.tri, i = f.next;
      f.next = kNext[i];
      --f.left;
      const uint32_t link = tris_[t].n[i];
      Tri& nb = tris_[link_tri(link)];
      if (nb.v[0] & kInCavity) {
        // Reached again by another path: the cavity's dual graph has a cycle, i.e. a vertex
        // inside the cavity. Exact predicates never do this.
        fail("the cavity enclosed a vertex (inconsistent predicates?)");
      }
      if (!(nb.v[0] & kTestedOut) && in_conflict(nb, p)) {
        nb.v[0] |= kInCavity;
        cavity_.push_back(link_tri(link));
        stack_.push_back({link_tri(link), kNext[link_edge(link)], 2});
      } else {
        nb.v[0] |= kTestedOut;
        const Tri& cav = tris_[t];
        boundary_.push_back({cav.v[kNext[i]] & kVertexMask, cav.v[kPrev[i]] & kVertexMask, link});
      }
    }
  }

  // Replaces the cavity by the triangles (q, u, w) over its boundary edges u→w, reusing the
  // cavity's slots (its own free list: a disk of C triangles with no inner vertex has C + 2
  // boundary edges, so exactly two slots are appended per insertion).
  void relink(uint32_t q) {
    const std::size_t b = boundary_.size(), c = cavity_.size();
    if (b != c + 2) {
      fail("the cavity is not a disk (inconsistent predicates?)",
           std::to_string(c) + " triangles, " + std::to_string(b) + " boundary edges");
    }
    for (std::size_t k = 0; k < b; ++k) {
      if (boundary_[k].w != boundary_[k + 1 == b ? 0 : k + 1].u)
        fail("the cavity boundary is not one cycle (inconsistent predicates?)");
    }
    cavity_.push_back(static_cast<uint32_t>(tris_.size()));
    cavity_.push_back(static_cast<uint32_t>(tris_.size() + 1));
    tris_.resize(tris_.size() + 2);
    const uint32_t* id = cavity_.data();
    last_ = kNone;
    for (std::size_t k = 0; k < b; ++k) {
      const BoundaryEdge& e = boundary_[k];
      Tri& t = tris_[id[k]];
      t.v = {q, e.u, e.w};
      // Across (w, q) is the next triangle's edge (q, w) = its edge 2; across (q, u) the
      // previous triangle's edge (u, q) = its edge 1.
      t.n = {e.outside, make_link(id[k + 1 == b ? 0 : k + 1], 2),
             make_link(id[k == 0 ? b - 1 : k - 1], 1)};
      Tri& outside = tris_[link_tri(e.outside)];
      outside.n[link_edge(e.outside)] = make_link(id[k], 0);
      outside.v[0] &= kVertexMask;
      if (e.u != inf_ && e.w != inf_) last_ = id[k];
    }
    // A star always has a real triangle (at most two boundary edges touch inf_).
    if (last_ == kNone) last_ = id[0];
  }

  std::vector<Point> pts_;  // in insertion order
  uint32_t inf_;
  std::vector<Tri> tris_;
  uint32_t last_ = 0;
  uint32_t rng_ = 0x2545f491u;
  uint32_t insertion_ = 0;  // the point being inserted and its input index, for messages
  uint64_t input_index_ = 0;
  // Scratch reused by every insertion (no allocation once they reach their largest size).
  std::vector<uint32_t> cavity_;
  std::vector<BoundaryEdge> boundary_;
  std::vector<Frame> stack_;
};

template <class K>
Mesh run(const Input& input) {
  Mesh mesh;
  mesh.vertices = input.points;
  const std::size_t n = input.points.size();
  if (n < 3) return mesh;
  if (n >= kMaxPoints)
    throw std::runtime_error("bowyer-watson: " + std::to_string(n) + " points, at most " +
                             std::to_string(kMaxPoints - 1) + " supported");
  // The kernels' precondition (the readers in core/ reject such input before it gets here).
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(input.points[i].x) || !std::isfinite(input.points[i].y))
      throw std::invalid_argument("bowyer-watson: input point " + std::to_string(i) +
                                  " has a coordinate that is not finite");

  // original[v]: the input index the mesh names for vertex v (the v-th point inserted); lowered
  // to the first copy as duplicates of v are met.
  std::vector<uint64_t> original = bowyer_watson_detail::brio_order(input.points, kOrderSeed);
  std::vector<Point> pts(n);
  for (std::size_t i = 0; i < n; ++i) {
    original[i] &= bowyer_watson_detail::kIndexMask;
    pts[i] = input.points[original[i]];
  }

  // The first triangle: point 0, the first point b distinct from it, the first point c off
  // their line. Points skipped on the way (copies of point 0, points on the line) are inserted
  // afterwards like any other, so each still becomes a vertex or merges with one.
  uint32_t b = 1;
  while (b < n && pts[b] == pts[0]) ++b;
  if (b == n) return mesh;
  uint32_t c = b + 1;
  int turn = 0;
  for (; c < n; ++c)
    if ((turn = K::orient2d(pts[0], pts[b], pts[c])) != 0) break;
  if (c == n) return mesh;  // all collinear

  Triangulation<K> dt(std::move(pts));
  if (turn > 0)
    dt.start(0, b, c);
  else
    dt.start(0, c, b);
  // previous: the vertex that point q - 1 is or merged into. Copies of one point are mostly
  // consecutive in the order (same round, same cell), so comparing with the previous point
  // catches them without a walk, which matters when predicates on them are slow (subnormals).
  uint32_t previous = 0;
  for (uint32_t q = 1; q < n; ++q) {
    if (q == b || q == c) {
      previous = q;
      continue;
    }
    const uint32_t same = dt.point(q) == dt.point(q - 1) ? previous : dt.insert(q, original[q]);
    if (same != kNone && original[q] < original[same]) original[same] = original[q];
    previous = same == kNone ? q : same;
  }

  const uint32_t inf = dt.infinite();
  mesh.triangles.reserve(2 * n);
  for (const Tri& t : dt.triangles()) {
    if (t.v[0] == inf || t.v[1] == inf || t.v[2] == inf) continue;
    mesh.triangles.push_back({static_cast<uint32_t>(original[t.v[0]]),
                              static_cast<uint32_t>(original[t.v[1]]),
                              static_cast<uint32_t>(original[t.v[2]])});
  }
  return mesh;
}

}  // namespace

Mesh bowyer_watson(const Input& input, const Options& options) {
  return predicates::with_kernel(options.kernel,
                                 [&](auto kernel) { return run<decltype(kernel)>(input); });
}

}  // namespace circumspect::impl
