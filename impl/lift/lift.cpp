// `lift`: the Delaunay triangulation as the lower convex hull of the points lifted to the
// paraboloid z = x² + y², built by our own randomized incremental 3D hull with a conflict graph
// (Clarkson and Shor; de Berg et al., Computational Geometry, ch. 11).
//
// The hull. Vertices are the input points (never lifted to doubles: every decision is an exact
// kernel sign on the original coordinates) plus one symbolic vertex `inf`, the point at infinity
// straight up. The hull of the lifted points together with `inf` has two kinds of facet:
//   lower facet (a, b, c)   a triangle of the triangulation, a→b→c counter-clockwise in the plane;
//                           q lies strictly beyond it (below its plane) iff
//                           orient3d_lifted(a, b, c, q) > 0, i.e. q is inside the circumcircle.
//   wall (u, w, inf)        a vertical half-plane over the hull edge w→u (interior on its left);
//                           q lies beyond it iff orient2d(u, w, q) > 0 (strictly outside that
//                           edge), or q is collinear with u, w and strictly between them.
// Why `inf` rather than the true upper hull: the walls replace every upper facet, so the initial
// simplex needs only three points that are not collinear in the plane instead of four lifted
// points that are not coplanar, which cocircular input (the lattice circle: every point on one
// circle) never provides; and the test for a wall is an exact orient2d. The second clause of the
// wall test breaks a tie: a point q on the open edge w u lies in the wall's vertical plane, and
// strictly beyond the lower facet on that edge (inside its circumcircle). Counted as beyond the
// wall too, it splits the edge and becomes a hull vertex; counted as not beyond, the cone would
// get the facet (w, u, q), vertical, with no area in the plane.
//
// Every facet stores its vertices in the orientation of the surface seen from outside and its
// three neighbours (nb[k] shares the edge v[k+1] → v[k+2], traversed the other way there), so
// the surface is a closed triangulated sphere. A wall keeps `inf` in slot 2.
//
// The conflict graph. Every point not yet inserted owns one facet it lies strictly beyond (its
// conflict facet); every facet heads a list of the points that own it, kept in cache-line chunks
// of three (id and coordinates) from one pool with a free list, so neither points nor facets
// cost an allocation: facets live in one vector and deleted slots are reused. Inserting p: the
// facets p lies strictly beyond form a topological disc that contains p's conflict facet (a
// breadth-first search from it finds them); they are replaced by a cone of new facets from p to
// the disc's boundary (the horizon), and each point of a deleted facet's list moves to a new
// facet it lies beyond. One exists: for q beyond a deleted facet f, the segment from q to an
// interior point x of f ends inside the new hull and every point of it but x lies strictly
// beyond f's plane, where the old hull has no point; it enters the new hull through a new facet,
// and q lies strictly beyond that facet's plane, since x, an interior point of the new hull, does
// not lie on it. (A q on an open hull edge, beyond its wall by the tie-break, goes to the new
// walls of the split edge when p is on that edge too, else into the circumcircle of the new
// lower facet on the edge.) The search for it goes around the cone from a guess (the new facet on one of
// f's horizon edges, then the facet the previous point of the same list went to), testing each
// new facet at most once; about 1.25 tests a move, measured on uniform and grid input.
//
// Degenerate lifts. A lifted point is always a vertex of the hull (the paraboloid is strictly
// convex), so it always lies strictly beyond some facet; cocircular points are coplanar lifted
// points, and "strictly beyond" leaves a coplanar facet in place: the new facet built on the
// edge it shares with the disc is coplanar with it (four cocircular points, either diagonal).
// A point on a lower facet's plane and inside the facet cannot occur (it would be a convex
// combination of the facet's corners and on the paraboloid); a point on a hull edge is strictly
// beyond the lower facet on that edge and beyond the wall by the tie-break above, so the disc
// holds both and the edge is split. Duplicates lie beyond exactly the facets their first
// inserted copy lies beyond, so they reach the relocation step together with it, are recognised
// there by equal coordinates and never inserted; the mesh names the lowest input index of each.
//
// Insertion order: a biased randomized insertion order (BRIO, Amenta, Choi and Rote): rounds of
// doubling size drawn at random with a fixed seed, each sorted along a Hilbert curve of quantised
// coordinates (doubles used for the order only, never for a decision). Consecutive insertions
// then touch nearby facets and points, which are numbered in insertion order. A random order
// gives O(n) facets created and O(n log n) point moves in expectation; with this order we
// measured 5 to 6 facets and about 31 moves per point at n = 10^6 (uniform and grid input).

#include "impl/lift/lift.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "impl/lift/insertion_order.h"
#include "impl/lift/lift_detail.h"
#include "predicates/kernel.h"

namespace circumspect::impl {
namespace {

using lift_detail::brio_order;
using lift_detail::Budgets;

constexpr uint32_t kNone = 0xFFFFFFFFu;

struct Facet {
  uint32_t v[3];   // corners, counter-clockwise seen from outside; v[2] == inf for a wall;
                   // v[0] == kNone for a free slot
  uint32_t nb[3];  // nb[k] is the facet across the edge v[k+1] → v[k+2]
  uint32_t head;   // first chunk of this facet's conflict list, or kNone
  uint32_t mark;   // 2·stamp + 1: beyond the point being inserted; 2·stamp + 2: not beyond
};

// A conflict list is a singly linked list of chunks, each one cache line holding up to three
// points with their coordinates: relocating a list reads it in runs and never loads the points'
// own records, which lie anywhere in memory (a list threaded through the points themselves would
// make every load wait for the previous one, and miss the cache on each).
struct alignas(64) Chunk {
  static constexpr uint32_t kCapacity = 3;
  Point p[kCapacity];
  uint32_t id[kCapacity];  // filled from slot 0, never empty; kNone in the slots not in use
  uint32_t next;           // the next chunk of the same list, or kNone
  uint32_t count() const { return id[2] != kNone ? 3 : id[1] != kNone ? 2 : 1; }
};
static_assert(sizeof(Chunk) == 64 && Chunk::kCapacity == 3);

// A point in insertion order with what the conflict graph keeps about it.
struct Record {
  Point p;
  uint32_t conf;  // the conflict facet while not inserted
  uint32_t dup;   // kNone, or the inserted vertex with the same coordinates
};

// Per vertex (inf included), during one insertion: the new facet whose horizon edge starts here.
struct HorizonMark {
  uint32_t stamp = 0;
  uint32_t facet = kNone;
};

// Collinear u, w, q (already decided by the kernel): is q strictly between u and w? On a line the
// order along it is the order of x (or of y when the line is vertical), so comparisons decide it.
bool strictly_between(const Point& u, const Point& w, const Point& q) {
  if (u.x != w.x) return (u.x < q.x && q.x < w.x) || (w.x < q.x && q.x < u.x);
  return (u.y < q.y && q.y < w.y) || (w.y < q.y && q.y < u.y);
}

template <class K>
class LowerHull {
 public:
  // Vertex id i is the point pts[order[i]]: ids are insertion ranks, so points inserted close
  // in time sit close in memory. `inf` is id m.
  LowerHull(const std::vector<Point>& pts, const std::vector<uint32_t>& order,
            const Budgets& budgets)
      : order_(order), m_(static_cast<uint32_t>(order.size())), inf_(m_) {
    rec_.resize(m_);
    for (uint32_t i = 0; i < m_; ++i) rec_[i] = Record{pts[order[i]], kNone, kNone};
    horizon_mark_.resize(std::size_t{m_} + 1);
    // A closed triangulated sphere on m + 1 vertices has 2m - 2 facets; the cone of one
    // insertion is allocated before the disc it replaces is freed.
    f_.reserve(2 * std::size_t{m_} + 64);
    scratch_.reserve(2 * std::size_t{m_} + 64);
    chunks_.reserve(m_ / 2 + 64);
    facet_budget_ = budgets.facets_per_point * uint64_t{m_} + budgets.extra;
    uint64_t lg = 1;
    while ((uint64_t{1} << lg) < m_) ++lg;
    relocation_budget_ = budgets.relocations_per_point_log * uint64_t{m_} * lg + budgets.extra;
  }

  // Builds the hull. False when the points are fewer than three distinct or all collinear.
  bool build() {
    if (!initial_simplex()) return false;
    for (uint32_t i = 0; i < m_; ++i) {
      if (i == a_ || i == b_ || i == c_ || rec_[i].dup != kNone) continue;
      insert(i);
    }
    return true;
  }

  // Lower facets with vertex ids mapped through `out` (internal id → output index).
  std::vector<Triangle> triangles(const std::vector<uint32_t>& out) const {
    std::vector<Triangle> tris;
    tris.reserve(f_.size() / 2 + 1);
    for (const Facet& f : f_)
      if (f.v[0] != kNone && f.v[2] != inf_)
        tris.push_back({out[f.v[0]], out[f.v[1]], out[f.v[2]]});
    return tris;
  }

  // kNone when point q is a vertex, else the vertex it duplicates.
  uint32_t duplicate_of(uint32_t q) const { return rec_[q].dup; }

 private:
  // Scratch per facet, valid only during one insertion.
  struct Scratch {
    uint32_t ring_pos;  // a new facet's position in the cone around the new vertex
    uint32_t hint;      // a deleted facet's new facet to try first for its points
  };

  struct HorizonEdge {
    uint32_t f;  // a facet of the disc
    int k;       // the slot of f opposite the horizon edge
  };

  const Point& pt(uint32_t v) const { return rec_[v].p; }

  // Is q strictly beyond facet f (with the wall clause of the header)?
  bool beyond(uint32_t f, const Point& q) const {
    const Facet& F = f_[f];
    const Point& a = pt(F.v[0]);
    const Point& b = pt(F.v[1]);
    if (F.v[2] == inf_) {
      const int s = K::orient2d(a, b, q);
      return s > 0 || (s == 0 && strictly_between(a, b, q));
    }
    return K::orient3d_lifted(a, b, pt(F.v[2]), q) > 0;
  }

  // Points are named by input index; `inserted_` counts the insertions begun.
  [[noreturn]] void fail(const std::string& what) const {
    std::string where = inserting_ == kNone ? std::string("while building the initial simplex")
                                            : "at insertion " + std::to_string(inserted_) +
                                                  " of " + std::to_string(m_) + " (input point " +
                                                  std::to_string(order_[inserting_]) + ")";
    throw std::runtime_error("lift: " + what + " " + where);
  }
  std::string input_point(uint32_t q) const { return "input point " + std::to_string(order_[q]); }

  uint32_t new_facet(uint32_t v0, uint32_t v1, uint32_t v2) {
    if (++facets_created_ > facet_budget_)
      fail("facet budget of " + std::to_string(facet_budget_) + " exhausted");
    uint32_t id;
    if (!free_.empty()) {
      id = free_.back();
      free_.pop_back();
    } else {
      id = static_cast<uint32_t>(f_.size());
      f_.emplace_back();
      scratch_.emplace_back();
    }
    f_[id] = Facet{{v0, v1, v2}, {kNone, kNone, kNone}, kNone, 0};
    return id;
  }

  static int slot_of(const Facet& f, uint32_t v) { return f.v[0] == v ? 0 : f.v[1] == v ? 1 : 2; }

  void push_conflict(uint32_t f, uint32_t q, const Point& pq) {
    uint32_t c = f_[f].head;
    uint32_t slot = c == kNone ? Chunk::kCapacity : chunks_[c].count();
    if (slot == Chunk::kCapacity) {
      uint32_t fresh;
      if (!free_chunks_.empty()) {
        fresh = free_chunks_.back();
        free_chunks_.pop_back();
      } else {
        fresh = static_cast<uint32_t>(chunks_.size());
        chunks_.emplace_back();
      }
      Chunk& fc = chunks_[fresh];
      fc.id[1] = fc.id[2] = kNone;
      fc.next = c;
      f_[f].head = c = fresh;
      slot = 0;
    }
    chunks_[c].p[slot] = pq;
    chunks_[c].id[slot] = q;
    rec_[q].conf = f;
  }

  // The first vertex, the first point distinct from it and the first point not collinear with
  // both, in insertion order: a triangle a, b, c (counter-clockwise) and the three walls over its
  // edges. Only three points not collinear in the plane are needed (cocircular ones are fine:
  // with inf, no four lifted points need to span space). Points skipped on the way (copies of the
  // first, points on the line of the first two) are ordinary points inserted later: one on that
  // line lies beyond the wall over the edge if it is strictly between the two, and strictly
  // beyond the wall of the other edge at the nearer end otherwise.
  bool initial_simplex() {
    if (m_ < 3) return false;
    a_ = 0;
    uint32_t b = 1;
    while (b < m_ && pt(b) == pt(a_)) ++b;
    if (b == m_) return false;
    uint32_t c = b + 1;
    int turn = 0;
    for (; c < m_; ++c) {
      turn = K::orient2d(pt(a_), pt(b), pt(c));
      if (turn != 0) break;
    }
    if (c == m_) return false;
    if (turn < 0) std::swap(b, c);
    b_ = b;
    c_ = c;

    const uint32_t t = new_facet(a_, b_, c_);
    const uint32_t w_bc = new_facet(c_, b_, inf_);  // over the hull edge b → c
    const uint32_t w_ca = new_facet(a_, c_, inf_);  // over c → a
    const uint32_t w_ab = new_facet(b_, a_, inf_);  // over a → b
    const uint32_t all[4] = {t, w_bc, w_ca, w_ab};
    // Glue every edge to its reverse in another facet (each edge occurs once in each direction).
    for (uint32_t f : all)
      for (int k = 0; k < 3; ++k) {
        const uint32_t x = f_[f].v[(k + 1) % 3], y = f_[f].v[(k + 2) % 3];
        for (uint32_t g : all)
          for (int j = 0; j < 3; ++j)
            if (g != f && f_[g].v[(j + 1) % 3] == y && f_[g].v[(j + 2) % 3] == x) f_[f].nb[k] = g;
      }

    for (uint32_t q = 0; q < m_; ++q) {
      if (q == a_ || q == b_ || q == c_) continue;
      const Point& p = pt(q);
      if (p == pt(a_) || p == pt(b_) || p == pt(c_)) {
        rec_[q].dup = p == pt(a_) ? a_ : p == pt(b_) ? b_ : c_;
        continue;
      }
      uint32_t home = kNone;
      for (uint32_t f : {w_bc, w_ca, w_ab, t})
        if (beyond(f, p)) {
          home = f;
          break;
        }
      if (home == kNone) fail(input_point(q) + " lies beyond no facet");
      push_conflict(home, q, p);
    }
    return true;
  }

  // Inserts vertex i: the disc it lies beyond, the cone that replaces it, the moves of the
  // disc's points, then the disc's slots freed.
  void insert(uint32_t i) {
    ++inserted_;
    inserting_ = i;
    ++stamp_;
    const Point p = pt(i);
    find_disc(i, p);
    build_cone(i);
    relocate(i, p);
    for (uint32_t f : disc_) {
      f_[f].v[0] = kNone;
      free_.push_back(f);
    }
  }

  uint32_t seen() const { return 2 * stamp_ + 1; }
  uint32_t unseen() const { return 2 * stamp_ + 2; }

  // The disc of facets p lies beyond, grown from p's conflict facet by breadth-first search; the
  // horizon is every (disc facet, slot) whose neighbour is not beyond. Marks make each facet
  // enter once, so the search ends; a disc as large as the hull means the kernel contradicted
  // itself (some facet is always left: p is a vertex of the new hull).
  void find_disc(uint32_t i, const Point& p) {
    const std::size_t live = f_.size() - free_.size();
    disc_.clear();
    horizon_.clear();
    const uint32_t f0 = rec_[i].conf;
    enter_disc(f0);
    for (std::size_t s = 0; s < disc_.size(); ++s) {
      const uint32_t f = disc_[s];
      for (int k = 0; k < 3; ++k) {
        const uint32_t g = f_[f].nb[k];
        if (f_[g].mark == seen()) continue;
        if (f_[g].mark != unseen()) {
          if (beyond(g, p)) {
            enter_disc(g);
            if (disc_.size() >= live) fail("the visible region grew over the whole hull");
            continue;
          }
          f_[g].mark = unseen();
        }
        horizon_.push_back({f, k});
      }
    }
  }

  // Prefetches what is read next about f: its neighbours (tested soon) and the first chunk of
  // its list (read after the cone is built); both are cache misses otherwise.
  void enter_disc(uint32_t f) {
    Facet& F = f_[f];
    F.mark = seen();
    scratch_[f].hint = kNone;
    disc_.push_back(f);
    for (uint32_t g : F.nb) __builtin_prefetch(&f_[g]);
    if (F.head != kNone) __builtin_prefetch(&chunks_[F.head]);
  }

  // The cone: one new facet per horizon edge x → y (as the disc facet traverses it), with the
  // corners (x, y, i) rotated to keep inf in slot 2, glued to the facet beyond the edge, then to
  // its two neighbours in the cone. Fills ring_ with the new facets in order around i and gives
  // every disc facet a hint (a new facet near it) for its points.
  void build_cone(uint32_t i) {
    // Each horizon vertex starts exactly one horizon edge when the disc is a disc.
    for (const auto& [f, k] : horizon_) {
      const uint32_t x = f_[f].v[(k + 1) % 3], y = f_[f].v[(k + 2) % 3], g = f_[f].nb[k];
      uint32_t n;
      int across;  // the slot of n opposite the edge x → y
      if (x == inf_) {
        n = new_facet(y, i, inf_);
        across = 1;
      } else if (y == inf_) {
        n = new_facet(i, x, inf_);
        across = 0;
      } else {
        n = new_facet(x, y, i);
        across = 2;
      }
      f_[n].nb[across] = g;
      Facet& G = f_[g];
      G.nb[G.nb[0] == f ? 0 : G.nb[1] == f ? 1 : 2] = n;
      HorizonMark& mark = horizon_mark_[x];
      if (mark.stamp == stamp_)
        fail("the visible region is not a disc (a vertex starts two horizon edges)");
      mark = {stamp_, n};
      if (scratch_[f].hint == kNone) scratch_[f].hint = n;
    }

    // n = (x, y, i) meets the new facet that starts at y along the edge y → i. Walking those
    // links from one new facet must come back to it after exactly one lap of all of them, never
    // sooner (two shorter cycles would mean a visible annulus).
    ring_.clear();
    const auto& [f1, k1] = horizon_.front();
    uint32_t n = horizon_mark_[f_[f1].v[(k1 + 1) % 3]].facet;
    for (std::size_t step = 0; step < horizon_.size(); ++step) {
      if (step > 0 && n == ring_.front()) fail("the horizon is more than one cycle");
      const Facet& N = f_[n];
      const int s = slot_of(N, i);
      const HorizonMark& at_y = horizon_mark_[N.v[(s + 2) % 3]];
      if (at_y.stamp != stamp_) fail("the horizon is not closed");
      Facet& G = f_[at_y.facet];
      f_[n].nb[(s + 1) % 3] = at_y.facet;
      G.nb[(slot_of(G, i) + 2) % 3] = n;
      scratch_[n].ring_pos = static_cast<uint32_t>(ring_.size());
      ring_.push_back(n);
      n = at_y.facet;
    }
    if (n != ring_.front()) fail("the horizon does not close");

    // A disc facet with no horizon edge borrows the hint of a disc neighbour, or takes any.
    for (uint32_t f : disc_) {
      if (scratch_[f].hint != kNone) continue;
      for (int k = 0; k < 3; ++k) {
        const uint32_t g = f_[f].nb[k];
        if (f_[g].mark == seen() && scratch_[g].hint != kNone) {
          scratch_[f].hint = scratch_[g].hint;
          break;
        }
      }
      if (scratch_[f].hint == kNone) scratch_[f].hint = ring_.front();
    }
  }

  // Moves every point of the disc's lists to a new facet it lies beyond, trying the cone around
  // i outward from a guess: pos, pos + 1, pos - 1, pos + 2, ... (mod h), each facet once. The
  // guess is the disc facet's hint, then wherever the list's previous point went (points of one
  // list are close together). A copy of p is recognised here and never inserted.
  void relocate(uint32_t i, const Point& p) {
    const auto h = static_cast<uint32_t>(ring_.size());
    for (uint32_t f : disc_) {
      uint32_t start = scratch_[scratch_[f].hint].ring_pos;
      for (uint32_t c = f_[f].head; c != kNone;) {
        const uint32_t next = chunks_[c].next;
        if (next != kNone) __builtin_prefetch(&chunks_[next]);
        for (uint32_t k = 0; k < Chunk::kCapacity; ++k) {
          // By index, not by reference: the pushes below may grow (move) the chunk pool.
          const uint32_t q = chunks_[c].id[k];
          if (q == kNone) break;
          if (q == i) continue;
          const Point pq = chunks_[c].p[k];
          if (pq == p) {
            rec_[q].dup = i;
            continue;
          }
          if (++relocations_ > relocation_budget_) fail("relocation budget exhausted");
          uint32_t home = kNone;
          for (uint32_t d = 0, pos = start; d < h; ++d) {
            if (d > 0) {
              const uint32_t off = (d + 1) / 2;
              pos = (d & 1) ? start + off : start + h - off;
              if (pos >= h) pos -= h;
            }
            if (beyond(ring_[pos], pq)) {
              home = ring_[pos];
              start = pos;
              break;
            }
          }
          if (home == kNone) fail(input_point(q) + " lies beyond no new facet");
          push_conflict(home, q, pq);
        }
        free_chunks_.push_back(c);  // after its last read: a push may reuse it from here on
        c = next;
      }
    }
  }

  const std::vector<uint32_t>& order_;  // vertex id → input index
  std::vector<Record> rec_;
  uint32_t m_, inf_;
  uint32_t inserting_ = kNone;
  uint32_t a_ = kNone, b_ = kNone, c_ = kNone;
  std::vector<Facet> f_;
  std::vector<Scratch> scratch_;
  std::vector<uint32_t> free_;
  std::vector<Chunk> chunks_;
  std::vector<uint32_t> free_chunks_;
  std::vector<HorizonMark> horizon_mark_;
  std::vector<uint32_t> disc_, ring_;
  std::vector<HorizonEdge> horizon_;
  uint32_t stamp_ = 0;
  uint64_t inserted_ = 0;
  uint64_t facets_created_ = 0, facet_budget_ = 0;
  uint64_t relocations_ = 0, relocation_budget_ = 0;
};

template <class K>
Mesh run(const Input& input, const Budgets& budgets) {
  Mesh mesh;
  mesh.vertices = input.points;
  const auto& in = input.points;
  // Facet ids (about 2 per point) and marks (2 per insertion) must fit in 32 bits.
  if (in.size() > (std::size_t{1} << 30))
    throw std::runtime_error("lift: more than 2^30 points do not fit its 32-bit ids");
  const std::vector<uint32_t> order = brio_order(in);

  LowerHull<K> hull(in, order, budgets);
  if (!hull.build()) return mesh;

  // Each vertex is named by the lowest input index among itself and its copies.
  std::vector<uint32_t> out(order);
  for (uint32_t q = 0; q < out.size(); ++q)
    if (const uint32_t v = hull.duplicate_of(q); v != kNone) out[v] = std::min(out[v], order[q]);
  mesh.triangles = hull.triangles(out);
  return mesh;
}

}  // namespace

Mesh lift_detail::lift(const Input& input, const Options& options, const Budgets& budgets) {
  return predicates::with_kernel(options.kernel,
                                 [&](auto k) { return run<decltype(k)>(input, budgets); });
}

Mesh lift(const Input& input, const Options& options) {
  return lift_detail::lift(input, options, Budgets{});
}

}  // namespace circumspect::impl
