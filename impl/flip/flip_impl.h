#pragma once
// flip: Lawson's algorithm, templated on the kernel (flip.cpp dispatches; the tests instantiate it
// with adversarial kernels to reach the step budgets).
//
// Phase 1, orient2d only: the distinct points are sorted (by default by distance from the
// coordinate-wise median, see FlipOrder in flip.h); the first point off the line of the first two
// makes the first triangle with them, the rest of that initial collinear run follows sorted along
// its line; then each point is fanned to the chain of hull edges it sees strictly. A point that
// sees no hull edge strictly is in the closed hull (never in the xy order; in the radial order
// only when the double-precision key misordered it): it is located by a straight walk and splits
// its triangle (1 -> 3), its interior edge (2 -> 4) or its hull edge (1 -> 2).
// Phase 2: every interior edge is queued; an edge whose opposite vertex is strictly inside the
// circumcircle (incircle > 0; cocircular = 0 is kept) is flipped and its four outer edges are
// queued again, unless already queued.
//
// Data structure: a half-edge array. Half-edges are allocated in twin pairs, so twin(h) = h ^ 1
// and an edge is h >> 1; each half-edge stores its origin and the next half-edge of its face.
// Faces are implicit cycles of `next`. Every face but one is a counter-clockwise triangle; the
// outer face is the hull boundary, a cycle of half-edges flagged `outer` that runs clockwise
// around the hull (its left side is outside). A flip rewrites the origins of one twin pair and
// six `next` links and touches nothing outside its quadrilateral.
//
// Invariants of phase 1 (each operation below keeps them; all signs are exact with Robust/Exact):
//   (I1) every triangle is strictly counter-clockwise, and the triangles tile the convex hull of
//        the points inserted so far;
//   (I2) the outer cycle visits every inserted point that lies on the hull boundary, collinear
//        hull points included: a hull edge leaves the boundary only when the new point sees it
//        strictly (orient2d > 0), never when the point is on its line;
//   (I3) hull_out[v] is v's outgoing outer half-edge when v is on the boundary, kNone otherwise.
// Phase 2 keeps (I1) because a flip is done only when the opposite vertex is strictly inside the
// circumcircle, and then the quadrilateral is strictly convex; the boundary never changes.
// When the queue is empty every interior edge has been tested since it last changed, so every
// interior edge is locally Delaunay (incircle <= 0), which for a triangulation of the hull is
// Delaunay. An edge that is flipped away never comes back (the lifted surface only goes down),
// so there are at most n(n-1)/2 flips: that is the flip loop's hard budget.

#include "impl/flip/flip.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"

namespace circumspect::impl::flip_detail {

constexpr uint32_t kNone = UINT32_MAX;
constexpr uint8_t kOuter = 1;   // on a half-edge: its face is the outer face
constexpr uint8_t kQueued = 2;  // on the even half-edge of an edge: the edge is in the flip queue

[[noreturn]] inline void fail(const std::string& what) { throw std::runtime_error("flip: " + what); }

struct HalfEdge {
  uint32_t origin;
  uint32_t next;
};

// Where a located point lies: strictly inside the face of `h`, or strictly inside edge `h`.
struct Location {
  bool on_edge;
  uint32_t h;
};

// The distinct points in insertion order, and for each the input index of its first copy.
struct Ordered {
  std::vector<Point> pts;
  std::vector<uint32_t> orig;
};

// The centre and the power-of-two scale of the heuristic keys below. The keys only order the
// points (and pick hull start edges): no decision depends on them being exact, so they are
// computed in doubles. Still, a wrong order costs time (a point that is not outside the hull of
// the earlier ones must be located), so the keys are made as faithful as cheap doubles allow:
// - the centre is the coordinate-wise median, an input value, so x - cx is accurate for points
//   near it (a bounding-box centre far from most points, as with coordinates from 2^-500 to
//   2^500, would round every small coordinate away);
// - coordinates are scaled by 2^shift before subtracting, so that every offset is at most about
//   2^502 and its square neither overflows nor, for most inputs, underflows.
struct Frame {
  double cx = 0, cy = 0;  // already scaled
  int shift = 0;

  explicit Frame(const std::vector<Point>& p) {
    double big = 0;
    for (const Point& q : p) big = std::max(big, std::max(std::abs(q.x), std::abs(q.y)));
    int e = 0;
    if (big > 0) std::frexp(big, &e);  // big < 2^e
    shift = 500 - e;
    std::vector<double> v(p.size());
    auto median = [&](auto coordinate) {
      for (std::size_t i = 0; i < p.size(); ++i) v[i] = coordinate(p[i]);
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
      return std::ldexp(v[v.size() / 2], shift);
    };
    cx = median([](const Point& q) { return q.x; });
    cy = median([](const Point& q) { return q.y; });
  }
  double dx(const Point& q) const { return std::ldexp(q.x, shift) - cx; }
  double dy(const Point& q) const { return std::ldexp(q.y, shift) - cy; }
  // Squared (scaled) distance from the centre: finite (at most about 2^1005), never NaN.
  double radial_key(const Point& q) const {
    double a = dx(q), b = dy(q);
    return a * a + b * b;
  }
  // A monotone stand-in for the angle around the centre, in [0, 1).
  double pseudo_angle(const Point& q) const {
    double a = dx(q), b = dy(q), s = std::abs(a) + std::abs(b);
    if (!(s > 0)) return 0;
    double t = a / s;  // in [-1, 1]
    double u = (b > 0 ? 3 - t : 1 + t) / 4;
    return u < 0 ? 0 : (u >= 1 ? 0 : u);
  }
};

// A point's sort key and its input index.
struct Keyed {
  uint64_t key;
  uint32_t idx;
};

// Stable LSD radix sort by key, 11 bits a pass; a pass in which every key has the same digit is
// skipped. The radial keys are non-negative doubles (+0 included), whose bit patterns order as
// the values do.
inline void radix_sort(std::vector<Keyed>& v) {
  constexpr int kBits = 11, kPasses = (64 + kBits - 1) / kBits;
  constexpr uint64_t kMask = (uint64_t{1} << kBits) - 1;
  if (v.size() < 2) return;
  std::vector<uint32_t> count(kPasses << kBits, 0);
  for (const Keyed& k : v)
    for (int p = 0; p < kPasses; ++p) ++count[(p << kBits) + ((k.key >> (p * kBits)) & kMask)];
  std::vector<Keyed> tmp(v.size());
  for (int p = 0; p < kPasses; ++p) {
    uint32_t* c = count.data() + (p << kBits);
    if (c[(v[0].key >> (p * kBits)) & kMask] == v.size()) continue;
    uint32_t sum = 0;
    for (uint64_t d = 0; d <= kMask; ++d) {
      const uint32_t here = c[d];
      c[d] = sum, sum += here;
    }
    for (const Keyed& k : v) tmp[c[(k.key >> (p * kBits)) & kMask]++] = k;
    v.swap(tmp);
  }
}

inline bool xy_less(const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Sorts, drops every copy of a point but the first (lowest input index), and returns the
// distinct points in the order the first triangulation will take them.
inline Ordered order_points(const std::vector<Point>& in, FlipOrder order, const Frame& frame) {
  const std::size_t n = in.size();
  Ordered out;
  if (order == FlipOrder::radial) {
    // Ties of the key are broken by (x, y, index), so all copies of a point (equal coordinates,
    // hence equal keys) are adjacent, first copy first.
    std::vector<Keyed> keyed(n);
    for (std::size_t i = 0; i < n; ++i)
      keyed[i] = {std::bit_cast<uint64_t>(frame.radial_key(in[i])), static_cast<uint32_t>(i)};
    radix_sort(keyed);
    for (std::size_t lo = 0, hi; lo < n; lo = hi) {
      for (hi = lo + 1; hi < n && keyed[hi].key == keyed[lo].key;) ++hi;
      if (hi - lo > 1)
        std::sort(keyed.begin() + lo, keyed.begin() + hi, [&](const Keyed& a, const Keyed& b) {
          const Point &p = in[a.idx], &q = in[b.idx];
          if (p.x != q.x) return p.x < q.x;
          if (p.y != q.y) return p.y < q.y;
          return a.idx < b.idx;
        });
    }
    out.pts.reserve(n), out.orig.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Point& p = in[keyed[i].idx];
      if (i > 0 && p == out.pts.back() && keyed[i].key == keyed[i - 1].key) continue;
      out.pts.push_back(p), out.orig.push_back(keyed[i].idx);
    }
    return out;
  }
  std::vector<uint32_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<uint32_t>(i);
  std::sort(idx.begin(), idx.end(), [&](uint32_t a, uint32_t b) {
    if (xy_less(in[a], in[b])) return true;
    if (xy_less(in[b], in[a])) return false;
    return a < b;
  });
  std::vector<uint8_t> first(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || !(in[idx[i]] == in[idx[i - 1]])) first[idx[i]] = 1;
  if (order == FlipOrder::xy) {
    for (uint32_t i : idx)
      if (first[i]) out.pts.push_back(in[i]), out.orig.push_back(i);
  } else {
    for (uint32_t i = 0; i < n; ++i)
      if (first[i]) out.pts.push_back(in[i]), out.orig.push_back(i);
  }
  return out;
}

template <class K>
class Lawson {
 public:
  Lawson(Ordered ordered, const Frame& frame, FlipOrder order, FlipStats& stats)
      : pts_(std::move(ordered.pts)), orig_(std::move(ordered.orig)), frame_(frame),
        order_(order), stats_(stats) {}

  // t0: when sorting began, so that sweep_seconds covers the sort and the first triangulation.
  Mesh run(const Input& input, bool lifo, std::chrono::steady_clock::time_point t0) {
    Mesh mesh;
    mesh.vertices = input.points;
    stats_.points = pts_.size();
    if (pts_.size() >= 3 && arrange_seed()) {
      build();
      auto t1 = std::chrono::steady_clock::now();
      stats_.sweep_seconds = std::chrono::duration<double>(t1 - t0).count();
      lifo ? flip_all<true>() : flip_all<false>();
      stats_.flip_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      emit(mesh);
    }
    return mesh;
  }

 private:
  // ---- storage -------------------------------------------------------------------------------
  std::vector<Point> pts_;      // distinct points, indexed by insertion order
  std::vector<uint32_t> orig_;  // input index of each
  Frame frame_;
  FlipOrder order_;
  FlipStats& stats_;

  // Sized once for the most half-edges m points can have, and not zero-filled: only [0, count_)
  // is ever read.
  std::unique_ptr<HalfEdge[]> he_;
  std::size_t he_capacity_ = 0;
  std::vector<uint8_t> flags_;     // kOuter per half-edge, kQueued on even half-edges
  std::size_t count_ = 0;          // half-edges in use; he_ and flags_ are sized once, for 6m
  std::vector<uint32_t> hull_in_;  // phase 1: the outer half-edge ending at v (valid with (I3))
  std::vector<uint32_t> bucket_;   // phase 1: each point's hash bucket
  std::vector<uint32_t> hull_out_; // (I3)
  std::vector<uint32_t> hash_;     // hull vertices by pseudo-angle: a start for the hull walk
  std::size_t hull_size_ = 0;      // number of outer half-edges

  uint32_t dest(uint32_t h) const { return he_[h ^ 1].origin; }
  const Point& at(uint32_t v) const { return pts_[v]; }
  bool outer(uint32_t h) const { return flags_[h] & kOuter; }

  uint32_t new_edge(uint32_t a, uint32_t b) {
    // A triangulation of m points has at most 3m - 3 edges whatever the predicates answer
    // (Euler), so the arrays sized for 6m half-edges never overflow; checked all the same.
    if (count_ + 2 > he_capacity_) fail("more edges than a triangulation of the points can have");
    const auto h = static_cast<uint32_t>(count_);
    count_ += 2;
    he_[h] = {a, kNone}, he_[h + 1] = {b, kNone};
    return h;
  }
  void link(uint32_t a, uint32_t b, uint32_t c) { he_[a].next = b, he_[b].next = c, he_[c].next = a; }
  void link_outer(uint32_t a, uint32_t b) { he_[a].next = b, hull_in_[he_[b].origin] = a; }
  uint32_t outer_prev(uint32_t g) const { return hull_in_[he_[g].origin]; }

  uint32_t bucket(const Point& p) const {
    double u = frame_.pseudo_angle(p) * static_cast<double>(hash_.size());
    auto b = static_cast<std::size_t>(u);
    return static_cast<uint32_t>(b < hash_.size() ? b : hash_.size() - 1);
  }
  void hash_vertex(uint32_t v) { hash_[bucket_[v]] = v; }

  // ---- the seed ------------------------------------------------------------------------------
  // Finds the first point off the line of the first two, and rearranges the order so that the
  // first triangle is (r0, r1, apex) and the rest of the initial collinear run follows it sorted
  // along the line: each of those is then outside the hull, beyond the end of the chain, and
  // sees the edge from the chain's end to the apex strictly. False when all points are collinear.
  bool arrange_seed() {
    const std::size_t m = pts_.size();
    std::size_t apex = 2;
    while (apex < m && K::orient2d(pts_[0], pts_[1], pts_[apex]) == 0) ++apex;
    if (apex == m) return false;
    if (apex > 2 || order_ != FlipOrder::xy) {
      std::vector<uint32_t> run(apex);
      for (uint32_t i = 0; i < apex; ++i) run[i] = i;
      std::sort(run.begin(), run.end(), [&](uint32_t a, uint32_t b) { return xy_less(pts_[a], pts_[b]); });
      std::vector<Point> p;
      std::vector<uint32_t> o;
      p.reserve(apex + 1), o.reserve(apex + 1);
      auto take = [&](uint32_t i) { p.push_back(pts_[i]), o.push_back(orig_[i]); };
      take(run[0]), take(run[1]), take(static_cast<uint32_t>(apex));
      for (std::size_t i = 2; i < apex; ++i) take(run[i]);
      std::copy(p.begin(), p.end(), pts_.begin());
      std::copy(o.begin(), o.end(), orig_.begin());
    }
    return true;
  }

  // ---- phase 1 -------------------------------------------------------------------------------
  void build() {
    const std::size_t m = pts_.size();
    he_capacity_ = 6 * m;
    he_ = std::make_unique_for_overwrite<HalfEdge[]>(he_capacity_);
    flags_.assign(he_capacity_, 0);
    hull_out_.assign(m, kNone), hull_in_.assign(m, kNone);
    hash_.assign(std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(m)))), kNone);
    bucket_.resize(m);
    for (uint32_t v = 0; v < m; ++v) bucket_[v] = bucket(at(v));

    uint32_t a = 0, b = 1, c = 2;
    if (K::orient2d(at(a), at(b), at(c)) < 0) std::swap(b, c);
    uint32_t ab = new_edge(a, b), bc = new_edge(b, c), ca = new_edge(c, a);
    link(ab, bc, ca);
    // The outer cycle runs clockwise: b->a, a->c, c->b.
    link_outer(ab ^ 1, ca ^ 1), link_outer(ca ^ 1, bc ^ 1), link_outer(bc ^ 1, ab ^ 1);
    for (uint32_t h : {ab ^ 1, bc ^ 1, ca ^ 1}) flags_[h] = kOuter, hull_out_[he_[h].origin] = h;
    hull_size_ = 3;
    for (uint32_t v : {a, b, c}) hash_vertex(v);
    stats_.outside_inserts = 3;

    uint32_t last = 2;  // a vertex on the hull, the xy sweep's start
    for (uint32_t p = 3; p < m; ++p) {
      uint32_t v = start_vertex(p, last);
      uint32_t start = outer_prev(hull_out_[v]);
      if (insert_outside(p, start)) {
        ++stats_.outside_inserts;
        last = p;
      } else {
        ++stats_.located_inserts;
        insert_located(p, locate(v, hull_out_[v], p));
      }
    }
    flags_.resize(count_);
    for (auto* v : {&hull_out_, &hull_in_, &bucket_, &hash_}) v->clear(), v->shrink_to_fit();
  }

  // A hull vertex near p. In the xy sweep the last fanned point is on the hull and sees p (p is
  // to its right, or above it on its vertical), so one of its two hull edges is visible; in the
  // other orders the hull vertex hashed nearest in angle around the centre, which is usually one
  // or two edges from the visible chain.
  uint32_t start_vertex(uint32_t p, uint32_t last) const {
    if (order_ == FlipOrder::xy && hull_out_[last] != kNone) return last;
    const std::size_t s = hash_.size();
    for (std::size_t i = 0, k = bucket_[p]; i < s; ++i) {
      uint32_t v = hash_[(k + i) % s];
      if (v != kNone && hull_out_[v] != kNone) return v;
    }
    return hull_out_[last] != kNone ? last : fail_no_hull_vertex(p);
  }
  [[noreturn]] uint32_t fail_no_hull_vertex(uint32_t p) const {
    fail("no hull vertex to start from at point " + std::to_string(orig_[p]));
  }

  // g is an outer half-edge u->w; p sees it strictly when p is strictly left of it (outside).
  bool sees(uint32_t p, uint32_t g) const { return K::orient2d(at(he_[g].origin), at(dest(g)), at(p)) > 0; }

  // Fans p to the chain of outer edges it sees strictly, if there is one (p strictly outside the
  // hull). The visible edges of a convex polygon form one contiguous chain. The walk looks for it
  // both ways from the start, one edge each way per step, so its cost is the distance from the
  // start to the chain even when the hull holds most of the points (points on a circle or on a
  // hull side) and the start lies just past the chain. Returns false, changing nothing, when p
  // sees no edge: then p is in the closed hull (every edge's closed half-plane holds it).
  bool insert_outside(uint32_t p, uint32_t start) {
    uint32_t g = start;
    if (!sees(p, g)) {
      uint32_t forward = start, backward = start;
      for (std::size_t seen = 1;;) {
        if (seen >= hull_size_) return false;
        forward = he_[forward].next, ++seen;
        if (sees(p, forward)) {
          g = forward;
          break;
        }
        if (seen >= hull_size_) return false;
        backward = outer_prev(backward), ++seen;
        if (sees(p, backward)) {
          g = backward;
          break;
        }
      }
    }
    uint32_t first = g, last = g;
    std::size_t chain = 1;
    while (sees(p, outer_prev(first))) {
      first = outer_prev(first);
      if (++chain >= hull_size_) fail_whole_hull(p);
    }
    while (sees(p, he_[last].next)) {
      last = he_[last].next;
      if (++chain >= hull_size_) fail_whole_hull(p);
    }
    const uint32_t before = outer_prev(first), after = he_[last].next;

    // Triangle i is (u_i, u_{i+1}, p) on the outer edge g_i = u_i -> u_{i+1}, which becomes its
    // interior half-edge; consecutive triangles share the spoke u_{i+1}-p.
    uint32_t spoke = new_edge(he_[first].origin, p);  // u_1 -> p, stays on the boundary
    const uint32_t first_spoke = spoke;
    for (uint32_t gi = first;;) {
      const uint32_t gn = he_[gi].next;
      const uint32_t s = new_edge(dest(gi), p);
      link(gi, s, spoke ^ 1);
      flags_[gi] = 0;
      if (gi == last) {
        spoke = s;
        break;
      }
      hull_out_[dest(gi)] = kNone;  // u_{i+1} is now interior
      spoke = s, gi = gn;
    }
    const uint32_t in = first_spoke, out = spoke ^ 1;  // u_1 -> p and p -> u_{k+1}
    flags_[in] = kOuter, flags_[out] = kOuter;
    link_outer(before, in), link_outer(in, out), link_outer(out, after);
    hull_out_[he_[in].origin] = in;
    hull_out_[p] = out;
    hull_size_ = hull_size_ + 2 - chain;
    hash_vertex(p), hash_vertex(he_[in].origin), hash_vertex(dest(out));
    return true;
  }
  [[noreturn]] void fail_whole_hull(uint32_t p) const {
    fail("point " + std::to_string(orig_[p]) + " sees every hull edge (inconsistent orient2d)");
  }

  // p strictly between a and b, given that p is on the line a-b on b's side of a.
  bool before_end(const Point& a, const Point& p, const Point& b) const {
    if (a.x != b.x) return a.x < b.x ? p.x < b.x : p.x > b.x;
    return a.y < b.y ? p.y < b.y : p.y > b.y;
  }

  // Straight walk from vertex v (outgoing half-edge hv) to p, which is in the closed hull. The
  // walk follows the segment v->p: from a vertex it finds the triangle whose closed wedge holds
  // the direction to p; across a triangle it leaves through the edge the segment crosses; when
  // the segment runs through a vertex it restarts there. It makes progress along the segment at
  // every step, so it ends in any triangulation (unlike the visibility walk), after at most one
  // visit per triangle and one turn around each vertex.
  Location locate(uint32_t v, uint32_t hv, uint32_t p) {
    const Point& q = at(p);
    const std::size_t budget = 2 * count_ + 64;
    std::size_t steps = 0;
    auto tick = [&] {
      if (++steps > budget)
        fail("point location ran out of steps (" + std::to_string(budget) + ") at point " + std::to_string(orig_[p]));
    };
    for (;;) {
      // At vertex v: find the triangle (v, a, b) with the direction to q in its closed wedge.
      uint32_t cross = kNone;
      uint32_t h = hv;
      bool found = false;
      do {
        tick();
        if (!outer(h)) {
          const uint32_t n1 = he_[h].next, n2 = he_[n1].next;
          const uint32_t a = dest(h), b = he_[n2].origin;
          const int oa = K::orient2d(at(v), at(a), q), ob = K::orient2d(at(v), at(b), q);
          if (oa >= 0 && ob <= 0) {
            found = true;
            if (oa == 0) {
              if (before_end(at(v), q, at(a))) return {true, h};
              v = a, hv = n1;
            } else if (ob == 0) {
              if (before_end(at(v), q, at(b))) return {true, n2};
              v = b, hv = n2;
            } else {
              const int o = K::orient2d(at(a), at(b), q);
              if (o > 0) return {false, h};
              if (o == 0) return {true, n1};
              cross = n1 ^ 1;
            }
            break;
          }
        }
        h = he_[h ^ 1].next;
      } while (h != hv);
      if (!found) fail("point location found no wedge around a vertex at point " + std::to_string(orig_[p]));
      if (cross == kNone) continue;  // moved to a vertex on the segment

      // Across triangles: t = L->R with L left of the line s->q and R right of it.
      const uint32_t s = v;
      uint32_t t = cross;
      for (;;) {
        tick();
        if (outer(t)) fail("point location left the hull at point " + std::to_string(orig_[p]));
        const uint32_t n1 = he_[t].next, n2 = he_[n1].next;
        const uint32_t l = he_[t].origin, r = he_[n1].origin, c = he_[n2].origin;
        const int sc = K::orient2d(at(s), q, at(c));
        if (sc > 0) {
          const int o = K::orient2d(at(r), at(c), q);
          if (o > 0) return {false, t};
          if (o == 0) return {true, n1};
          t = n1 ^ 1;
        } else if (sc < 0) {
          const int o = K::orient2d(at(c), at(l), q);
          if (o > 0) return {false, t};
          if (o == 0) return {true, n2};
          t = n2 ^ 1;
        } else {
          if (K::orient2d(at(r), at(c), q) > 0 && K::orient2d(at(c), at(l), q) > 0) return {false, t};
          v = c, hv = n2;  // q is beyond c on the segment
          break;
        }
      }
    }
  }

  void insert_located(uint32_t p, Location loc) {
    if (!loc.on_edge) {
      // 1 -> 3: the face h0 = a->b, h1 = b->c, h2 = c->a around p.
      const uint32_t h0 = loc.h, h1 = he_[h0].next, h2 = he_[h1].next;
      const uint32_t ea = new_edge(he_[h0].origin, p), eb = new_edge(he_[h1].origin, p),
                     ec = new_edge(he_[h2].origin, p);
      link(h0, eb, ea ^ 1), link(h1, ec, eb ^ 1), link(h2, ea, ec ^ 1);
      return;
    }
    uint32_t h = loc.h;
    if (outer(h)) h ^= 1;
    const uint32_t t = h ^ 1;
    const uint32_t h1 = he_[h].next, h2 = he_[h1].next;  // h = a->b, h1 = b->c, h2 = c->a
    const uint32_t b = dest(h), c = he_[h2].origin;
    const uint32_t pb = new_edge(p, b), pc = new_edge(p, c);
    if (outer(t)) {
      // p on the hull edge a-b: the triangle splits in two, p joins the boundary between b and a.
      const uint32_t before = outer_prev(t), after = he_[t].next;
      he_[t].origin = p;  // t is now p->a, h is a->p
      link(h, pc, h2), link(pb, h1, pc ^ 1);
      flags_[pb ^ 1] = kOuter;
      link_outer(before, pb ^ 1), link_outer(pb ^ 1, t), link_outer(t, after);
      hull_out_[b] = pb ^ 1, hull_out_[p] = t;
      ++hull_size_;
      hash_vertex(p);
      return;
    }
    // p inside the interior edge a-b: 2 -> 4. t = b->a, t1 = a->d, t2 = d->b.
    const uint32_t t1 = he_[t].next, t2 = he_[t1].next;
    const uint32_t d = he_[t2].origin;
    const uint32_t pd = new_edge(p, d);
    he_[t].origin = p;  // t is now p->a, h is a->p
    link(h, pc, h2), link(pb, h1, pc ^ 1);
    link(t, t1, pd ^ 1), link(t2, pb ^ 1, pd);
  }

  // ---- phase 2 -------------------------------------------------------------------------------
  bool interior_edge(uint32_t e) const { return !((flags_[2 * e] | flags_[2 * e + 1]) & kOuter); }

  template <bool kLifo>
  void flip_all() {
    const auto edges = static_cast<uint32_t>(count_ / 2);
    // A ring of capacity `edges` suffices: the kQueued flag keeps each edge in it at most once.
    auto ring = std::make_unique_for_overwrite<uint32_t[]>(edges);
    std::size_t head = 0, size = 0;
    auto push = [&](uint32_t e) {
      if (flags_[2 * e] & kQueued) return;
      if (!interior_edge(e)) return;
      flags_[2 * e] |= kQueued;
      if constexpr (kLifo) {
        ring[size] = e;
      } else {
        std::size_t at = head + size;
        ring[at >= edges ? at - edges : at] = e;
      }
      ++size;
    };
    for (uint32_t e = 0; e < edges; ++e) push(e);
    stats_.first_interior_edges = size;

    const uint64_t m = pts_.size();
    const uint64_t flip_budget = m * (m - 1) / 2;
    uint64_t flips = 0, tests = 0;
    while (size > 0) {
      uint32_t e;
      if constexpr (kLifo) {
        e = ring[--size];
      } else {
        e = ring[head];
        head = head + 1 == edges ? 0 : head + 1;
        --size;
      }
      flags_[2 * e] &= static_cast<uint8_t>(~kQueued);
      ++tests;
      // h = a->b in triangle (a, b, c), t = b->a in triangle (b, a, d).
      const uint32_t h = 2 * e, t = h + 1;
      const uint32_t h1 = he_[h].next, h2 = he_[h1].next, t1 = he_[t].next, t2 = he_[t1].next;
      const uint32_t a = he_[h].origin, b = he_[t].origin, c = he_[h2].origin, d = he_[t2].origin;
      if (K::incircle(at(a), at(b), at(c), at(d)) <= 0) continue;
      if (c == d) fail("flip loop met two triangles on the same three vertices at edge " + std::to_string(e));
      if (++flips > flip_budget)
        fail("flip loop ran out of its budget of n(n-1)/2 = " + std::to_string(flip_budget) +
             " flips with " + std::to_string(size) + " edges queued (inconsistent incircle?)");
      // The quadrilateral a, d, b, c is strictly convex; the new diagonal is d-c, and the
      // triangles become (c, a, d) and (d, b, c). The four outer half-edges keep their twins.
      he_[h].origin = d, he_[t].origin = c;
      link(h, h2, t1), link(t, t2, h1);
      push(h1 >> 1), push(h2 >> 1), push(t1 >> 1), push(t2 >> 1);
    }
    stats_.flips = flips;
    stats_.incircle_tests = tests;
  }

  // ---- output --------------------------------------------------------------------------------
  void emit(Mesh& mesh) const {
    mesh.triangles.reserve(count_ / 3);
    for (uint32_t h = 0; h < count_; ++h) {
      if (outer(h)) continue;
      const uint32_t n1 = he_[h].next, n2 = he_[n1].next;
      if (h < n1 && h < n2)
        mesh.triangles.push_back({orig_[he_[h].origin], orig_[he_[n1].origin], orig_[he_[n2].origin]});
    }
  }
};

template <class K>
Mesh run(const Input& input, FlipStats& stats, const FlipTuning& tuning) {
  if (input.points.size() >= UINT32_MAX / 8) fail("too many points for 32-bit half-edge indices");
  if (input.points.empty()) return Mesh{input.points, {}, {}};
  const auto t0 = std::chrono::steady_clock::now();
  Frame frame(input.points);
  Lawson<K> lawson(order_points(input.points, tuning.order, frame), frame, tuning.order, stats);
  return lawson.run(input, tuning.lifo, t0);
}

}  // namespace circumspect::impl::flip_detail
