#pragma once
// cdt: the algorithm, templated on the kernel (cdt.cpp dispatches; the tests instantiate it too).
//
// Data structure. Triangles store three vertices counter-clockwise and three neighbours:
// n[i] lies across edge i, the edge opposite v[i] (from v[i+1] to v[i+2]). Bit i of `fixed` says
// edge i is a constraint; both triangles of an edge carry the bit. The hull is closed by ghost
// triangles: one vertex is kGhost, the vertex at infinity, and the other two are a hull edge
// traversed the other way from its solid triangle, so substituting a point beyond the hull edge
// for kGhost gives a counter-clockwise triangle. The ghosts form a ring around the hull, so
// every vertex's triangles form one closed cycle (rotate() walks it). vtri[v] is some triangle
// holding v, kept true by writing it for every vertex of every triangle written (put()).
//
// Invariants between operations (all signs exact with Robust and Exact):
//   (I1) the solid triangles are strictly counter-clockwise and tile the convex hull of the
//        inserted points; every inserted point is a vertex, collinear hull points included;
//   (I2) every unconstrained edge between two solid triangles is locally Delaunay
//        (incircle <= 0: cocircular is kept), so the triangulation is the constrained Delaunay
//        triangulation of the inserted points and the fixed edges (the CDT lemma);
//   (I3) neighbour links are symmetric and every fixed edge is fixed on both sides.
//
// Points: located by a stochastic visibility walk (a random first edge among the three, which
// terminates in any triangulation, not only Delaunay ones), then the triangle split 1 -> 3, the
// edge 2 -> 4 (a hull edge: 1 -> 2 plus two ghosts), or, outside, the point joined to every hull
// edge it sees strictly (the ghosts there become solid, two new ghosts close the ring). Then
// Lawson: the edges opposite the new point are flipped while the opposite vertex is strictly
// inside the circumcircle. An edge flipped away never returns (the lifted surface only goes
// down), which is what the flip budgets count on.
//
// Segments: from a, the wedge of the triangle the segment leaves through; then the walk across
// the triangles it crosses. A vertex exactly on the open segment splits it (both pieces go on
// the work list); a fixed edge crossed is a crossing (Steiner point, see cdt.h); otherwise the
// crossed edges are flipped (Sloan): an edge whose quadrilateral is strictly convex is flipped,
// and its new diagonal goes back on the queue if it still crosses the segment; one that is not
// convex waits. With no vertex on the open segment some crossed edge is always flippable, so
// this ends with the segment an edge. Then every edge of the triangles touching a new edge is
// tested and flipped as in (I2) until none is left: the corridor's triangles are the only ones
// that changed, so (I2) holds again.
//
// Holes: a flood over solid triangles across unfixed edges (cdt.h says from where).

#include "impl/cdt/cdt.h"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/types.h"

namespace circumspect::impl::cdt_detail {

constexpr uint32_t kNone = UINT32_MAX;
constexpr uint32_t kGhost = UINT32_MAX - 1;

[[noreturn]] inline void fail(const std::string& what) { throw std::runtime_error("cdt: " + what); }

inline int next3(int i) { return i == 2 ? 0 : i + 1; }
inline int prev3(int i) { return i == 0 ? 2 : i - 1; }

struct Tri {
  std::array<uint32_t, 3> v;
  std::array<uint32_t, 3> n;
  uint8_t fixed = 0;
  bool ghost() const { return v[0] == kGhost || v[1] == kGhost || v[2] == kGhost; }
  int index(uint32_t x) const { return v[0] == x ? 0 : v[1] == x ? 1 : v[2] == x ? 2 : -1; }
  int link(uint32_t t) const { return n[0] == t ? 0 : n[1] == t ? 1 : n[2] == t ? 2 : -1; }
  bool is_fixed(int i) const { return (fixed >> i) & 1; }
};

inline uint64_t edge_key(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t{a} << 32 | b) : (uint64_t{b} << 32 | a);
}

// Monotone and gapless map of the finite doubles onto unsigned integers, -0 and +0 together:
// consecutive doubles map to consecutive integers (ulps_apart counts with it).
inline uint64_t order_bits(double x) {
  const uint64_t b = std::bit_cast<uint64_t>(x);
  return (b >> 63) ? ~b + 1 : (b | (uint64_t{1} << 63));
}

// Where a located point lies.
struct Location {
  enum Kind { inside, edge, vertex, outside } kind;
  uint32_t t;      // inside/edge: a solid triangle holding it; outside: a ghost it is beyond
  int i = -1;      // edge: the edge of t it lies on
  uint32_t v = kNone;  // vertex: the vertex it coincides with
};

template <class K>
class Builder {
 public:
  Builder(const Input& input, const Options& options, CdtStats& stats)
      : input_(input), options_(options), stats_(stats), pts_(input.points) {}

  Mesh run() {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<uint32_t> order = distinct_in_insertion_order();
    stats_.points = order.size();
    const bool two_d = insert_points(order);
    const auto t1 = std::chrono::steady_clock::now();
    Mesh mesh;
    mesh.vertices = input_.points;
    if (two_d) {
      insert_segments();
      eat();
      output(mesh);
    }
    stats_.point_seconds = std::chrono::duration<double>(t1 - t0).count();
    stats_.segment_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    return mesh;
  }

 protected:  // refine_impl.h (the refinement mode) extends the builder
  // ---- points -----------------------------------------------------------------------------

  // The insertion order: a biased randomized insertion order (BRIO, Amenta, Choi and Rote 2003)
  // whose rounds are each put in a kd-median curve order. A point's round comes from a hash of
  // its index, geometric from the last (about n/2, n/4, ... points), which keeps the expected
  // number of flips per point constant whatever the input's order in space: a curve order alone
  // inserts convex or nearly collinear input (the parabola, points spread along the axes by
  // mixed magnitudes) so that each point flips a long fan, quadratic in n. Within a round,
  // halving by the median, alternately in x and y, and reversing the second half's direction on
  // the other axis, keeps consecutive points close; it compares coordinates only, so it adapts
  // to any spread of magnitudes (an ulp grid beside far points, 1e-150 beside 1e150), where a
  // curve over quantised coordinates puts whole clusters in one cell. The order decides how long
  // walks and flip sequences are, never the triangulation: every decision is a kernel sign.
  // Deterministic: the hash is splitmix64 and std::nth_element depends only on its input.
  std::vector<uint32_t> distinct_in_insertion_order() {
    const std::size_t n = pts_.size();
    rep_.resize(n);
    std::vector<uint32_t> idx(n);
    for (uint32_t i = 0; i < n; ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](uint32_t a, uint32_t b) {
      const Point &p = pts_[a], &q = pts_[b];
      if (p.x != q.x) return p.x < q.x;
      if (p.y != q.y) return p.y < q.y;
      return a < b;
    });
    std::vector<Ranked> ranked;
    ranked.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      const uint32_t i = idx[k];
      if (k > 0 && pts_[i] == pts_[idx[k - 1]]) {
        rep_[i] = rep_[idx[k - 1]];
        continue;
      }
      rep_[i] = i;
      ranked.push_back({pts_[i], i, brio_round(i)});
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Ranked& a, const Ranked& b) { return a.round < b.round; });
    for (std::size_t b = 0, e = 0; b < ranked.size(); b = e) {
      for (e = b + 1; e < ranked.size() && ranked[e].round == ranked[b].round;) ++e;
      median_order(ranked.data() + b, ranked.data() + e, 0, false, false);
    }
    std::vector<uint32_t> order(ranked.size());
    for (std::size_t k = 0; k < ranked.size(); ++k) order[k] = ranked[k].index;
    return order;
  }

  struct Ranked {
    Point p;
    uint32_t index;
    uint32_t round;
  };

  // Round 0 ... kRounds; P(round = kRounds - r) = 2^-(r+1) (the count of trailing ones of a hash).
  static constexpr uint32_t kRounds = 20;
  static uint32_t brio_round(uint32_t i) {
    uint64_t z = i + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return kRounds - std::min(kRounds, static_cast<uint32_t>(std::countr_one(z)));
  }

  // Orders [b, e) by recursive median halving on `axis` (0 = x, 1 = y); `down_x`, `down_y` say
  // that this range runs that axis downward. The second half runs the other axis the other way,
  // so each half starts where the one before it ended. Depth at most log2(e - b).
  static void median_order(Ranked* b, Ranked* e, int axis, bool down_x, bool down_y) {
    if (e - b <= 2) return;
    Ranked* m = b + (e - b) / 2;
    const bool down = axis == 0 ? down_x : down_y;
    std::nth_element(b, m, e, [axis, down](const Ranked& u, const Ranked& v) {
      const double a = axis == 0 ? u.p.x : u.p.y, c = axis == 0 ? v.p.x : v.p.y;
      return down ? c < a : a < c;
    });
    if (axis == 0) {
      median_order(b, m, 1, down_x, down_y);
      median_order(m, e, 1, down_x, !down_y);
    } else {
      median_order(b, m, 0, down_x, down_y);
      median_order(m, e, 0, !down_x, down_y);
    }
  }

  // False when the distinct points are fewer than three or all collinear.
  bool insert_points(std::vector<uint32_t>& order) {
    vtri_.assign(pts_.size(), kNone);
    if (order.size() < 3) return false;
    std::size_t third = 2;
    while (third < order.size() &&
           K::orient2d(pts_[order[0]], pts_[order[1]], pts_[order[third]]) == 0)
      ++third;
    if (third == order.size()) return false;
    // The first triangle takes the first two points and the first one off their line; the
    // points skipped on the line come next, so the walks stay short.
    std::rotate(order.begin() + 2, order.begin() + static_cast<std::ptrdiff_t>(third),
                order.begin() + static_cast<std::ptrdiff_t>(third) + 1);
    first_triangle(order[0], order[1], order[2]);
    for (std::size_t k = 3; k < order.size(); ++k) insert_point(order[k], stats_.point_flips);
    return true;
  }

  void first_triangle(uint32_t a, uint32_t b, uint32_t c) {
    if (K::orient2d(pts_[a], pts_[b], pts_[c]) < 0) std::swap(b, c);
    tris_.resize(4);
    // Solid 0 = (a, b, c); ghost 1 across (b, c), 2 across (c, a), 3 across (a, b).
    put(0, {a, b, c}, {1, 2, 3});
    put(1, {c, b, kGhost}, {3, 2, 0});
    put(2, {a, c, kGhost}, {1, 3, 0});
    put(3, {b, a, kGhost}, {2, 1, 0});
    last_ = 0;
  }

  void put(uint32_t t, std::array<uint32_t, 3> v, std::array<uint32_t, 3> n, uint8_t fixed = 0) {
    tris_[t].v = v;
    tris_[t].n = n;
    tris_[t].fixed = fixed;
    for (uint32_t x : v)
      if (x != kGhost) vtri_[x] = t;
  }

  uint32_t fresh() {
    tris_.push_back({});
    return static_cast<uint32_t>(tris_.size() - 1);
  }

  // In neighbour `t`, the link that pointed to `from` now points to `to`.
  void relink(uint32_t t, uint32_t from, uint32_t to) {
    const int j = tris_[t].link(from);
    if (j < 0) fail("neighbour links are not symmetric");
    tris_[t].n[j] = to;
  }

  uint64_t budget() const { return 16 * static_cast<uint64_t>(tris_.size()) + 1024; }

  uint32_t random3() {
    rng_ ^= rng_ << 13;
    rng_ ^= rng_ >> 7;
    rng_ ^= rng_ << 17;
    return static_cast<uint32_t>(rng_ % 3);
  }

  // Whether p lies strictly between a and b on their common line (p collinear with them).
  static bool between(const Point& a, const Point& b, const Point& p) {
    if (a.x != b.x) return (a.x < p.x && p.x < b.x) || (b.x < p.x && p.x < a.x);
    return (a.y < p.y && p.y < b.y) || (b.y < p.y && p.y < a.y);
  }
  // Whether p, collinear with a and b and not a, lies on the side of a where b is.
  static bool same_side_of(const Point& a, const Point& b, const Point& p) {
    if (a.x != b.x) return (b.x > a.x) == (p.x > a.x);
    return (b.y > a.y) == (p.y > a.y);
  }

  Location locate(const Point& p, uint32_t start) {
    uint32_t t = start, prev = kNone;
    const uint64_t limit = budget();
    for (uint64_t step = 0; step < limit; ++step) {
      ++stats_.locate_steps;
      const Tri& T = tris_[t];
      const int g = T.index(kGhost);
      if (g >= 0) {
        const uint32_t a = T.v[next3(g)], b = T.v[prev3(g)];
        const int o = K::orient2d(pts_[a], pts_[b], p);
        if (o > 0) return {Location::outside, t};
        prev = t;
        if (o < 0) {
          t = T.n[g];
          continue;
        }
        if (p == pts_[a]) return {Location::vertex, t, -1, a};
        if (p == pts_[b]) return {Location::vertex, t, -1, b};
        if (between(pts_[a], pts_[b], p)) {
          const uint32_t s = T.n[g];
          return {Location::edge, s, tris_[s].link(t)};
        }
        // On the hull edge's line beyond one end: along the ring of ghosts.
        t = same_side_of(pts_[a], pts_[b], p) ? T.n[next3(g)] : T.n[prev3(g)];
        continue;
      }
      const int r = static_cast<int>(random3());
      bool moved = false;
      for (int k = 0; k < 3 && !moved; ++k) {
        const int i = (r + k) % 3;
        if (T.n[i] == prev) continue;  // p is strictly on this side of the edge it came over
        if (K::orient2d(pts_[T.v[next3(i)]], pts_[T.v[prev3(i)]], p) < 0) {
          prev = t;
          t = T.n[i];
          moved = true;
        }
      }
      if (moved) continue;
      int zeros = 0, on = -1;
      for (int i = 0; i < 3; ++i)
        if (K::orient2d(pts_[T.v[next3(i)]], pts_[T.v[prev3(i)]], p) == 0) ++zeros, on = i;
      if (zeros == 0) return {Location::inside, t};
      if (zeros == 1) return {Location::edge, t, on};
      for (uint32_t x : T.v)
        if (pts_[x] == p) return {Location::vertex, t, -1, x};
      fail("a point on two edges of a triangle is none of its vertices (point location)");
    }
    fail("point location ran out of its step budget");
  }

  // Inserts vertex id (pts_[id] set); returns the vertex at that location, which is an older
  // one when it coincides with it.
  uint32_t insert_point(uint32_t id, uint64_t& flips) {
    const Point p = pts_[id];
    const Location at = locate(p, last_);
    if (at.kind == Location::vertex) return at.v;
    stack_.clear();
    switch (at.kind) {
      case Location::inside: split_triangle(at.t, id); break;
      case Location::edge: split_edge(at.t, at.i, id); break;
      case Location::outside: join_outside(at.t, id); break;
      case Location::vertex: break;
    }
    legalize_around(id, flips);
    last_ = vtri_[id];
    return id;
  }

  void split_triangle(uint32_t t, uint32_t p) {
    const Tri T = tris_[t];
    const auto [a, b, c] = T.v;
    const uint32_t t1 = fresh(), t2 = fresh();
    // (a, b, p) keeps edge 2 of T, (b, c, p) edge 0, (c, a, p) edge 1.
    put(t, {a, b, p}, {t1, t2, T.n[2]}, static_cast<uint8_t>(T.is_fixed(2) << 2));
    put(t1, {b, c, p}, {t2, t, T.n[0]}, static_cast<uint8_t>(T.is_fixed(0) << 2));
    put(t2, {c, a, p}, {t, t1, T.n[1]}, static_cast<uint8_t>(T.is_fixed(1) << 2));
    relink(T.n[0], t, t1);
    relink(T.n[1], t, t2);
    stack_.insert(stack_.end(), {{t, 2}, {t1, 2}, {t2, 2}});
  }

  // p lies in the open edge i of solid t. A constraint there stays one, as two pieces.
  void split_edge(uint32_t t, int i, uint32_t p) {
    const Tri T = tris_[t];
    const uint32_t u = T.n[i];
    const Tri U = tris_[u];
    const int j = U.link(t);
    const uint32_t a = T.v[i], b = T.v[next3(i)], c = T.v[prev3(i)];
    const uint32_t d = U.v[j];  // kGhost when (b, c) is a hull edge
    const uint8_t f = T.is_fixed(i);
    const uint32_t t2 = fresh(), u2 = fresh();
    // t = (a, b, p), t2 = (a, p, c), u = (d, c, p), u2 = (d, p, b).
    put(t, {a, b, p}, {u2, t2, T.n[prev3(i)]},
        static_cast<uint8_t>(f | (T.is_fixed(prev3(i)) << 2)));
    put(t2, {a, p, c}, {u, T.n[next3(i)], t},
        static_cast<uint8_t>(f | (T.is_fixed(next3(i)) << 1)));
    put(u, {d, c, p}, {t2, u2, U.n[prev3(j)]},
        static_cast<uint8_t>(f | (U.is_fixed(prev3(j)) << 2)));
    put(u2, {d, p, b}, {t, U.n[next3(j)], u},
        static_cast<uint8_t>(f | (U.is_fixed(next3(j)) << 1)));
    relink(T.n[next3(i)], t, t2);
    relink(U.n[next3(j)], u, u2);
    if (f) {
      const auto it = owner_.find(edge_key(b, c));
      const uint32_t owner = it == owner_.end() ? kNone : it->second;
      if (it != owner_.end()) owner_.erase(it);
      owner_[edge_key(b, p)] = owner;
      owner_[edge_key(p, c)] = owner;
    }
    stack_.insert(stack_.end(), {{t, 2}, {t2, 1}, {u, 2}, {u2, 1}});
  }

  // p is beyond the hull edge of ghost g: every ghost whose hull edge p sees strictly becomes
  // the solid triangle of that edge and p; they form one run along the ring.
  void join_outside(uint32_t g, uint32_t p) {
    auto hull_edge_sees = [&](uint32_t h) {
      const Tri& H = tris_[h];
      const int k = H.index(kGhost);
      return K::orient2d(pts_[H.v[next3(k)]], pts_[H.v[prev3(k)]], pts_[p]) > 0;
    };
    // The run's first and last ghosts, walking the ring backward and forward from g.
    uint32_t first = g, last = g;
    const uint64_t limit = budget();
    uint64_t steps = 0;
    for (;;) {
      const Tri& F = tris_[first];
      const uint32_t before = F.n[prev3(F.index(kGhost))];
      if (before == g || !hull_edge_sees(before)) break;
      first = before;
      if (++steps > limit) fail("joining a point outside the hull ran out of its step budget");
    }
    for (;;) {
      const Tri& L = tris_[last];
      const uint32_t after = L.n[next3(L.index(kGhost))];
      if (after == first || !hull_edge_sees(after)) break;
      last = after;
      if (++steps > limit) fail("joining a point outside the hull ran out of its step budget");
    }
    const int gf = tris_[first].index(kGhost), gl = tris_[last].index(kGhost);
    const uint32_t x0 = tris_[first].v[next3(gf)];  // where the run starts on the hull
    const uint32_t y1 = tris_[last].v[prev3(gl)];   // where it ends
    const uint32_t before = tris_[first].n[prev3(gf)], after = tris_[last].n[next3(gl)];
    const uint32_t n1 = fresh(), n2 = fresh();
    // The run, each ghost's kGhost replaced by p (counter-clockwise, as the ghost convention
    // promises for a point beyond its edge); the links inside the run are already right.
    for (uint32_t h = first;;) {
      Tri& H = tris_[h];
      const int k = H.index(kGhost);
      H.v[k] = p;
      vtri_[p] = h;
      stack_.push_back({h, k});
      if (h == last) break;
      h = H.n[next3(k)];
    }
    // New ghosts (x0, p) and (p, y1) close the ring.
    tris_[first].n[prev3(gf)] = n1;
    tris_[last].n[next3(gl)] = n2;
    put(n1, {x0, p, kGhost}, {n2, before, first});
    put(n2, {p, y1, kGhost}, {after, n1, last});
    relink(before, first, n1);
    relink(after, last, n2);
  }

  // Lawson after inserting p: the stack holds (triangle, index of p), the edge opposite p.
  void legalize_around(uint32_t p, uint64_t& flips) {
    const uint64_t limit = budget();
    uint64_t steps = 0;
    while (!stack_.empty()) {
      const auto [t, i] = stack_.back();
      stack_.pop_back();
      if (++steps > limit) fail("flipping after a point insertion ran out of its step budget");
      if (tris_[t].v[i] != p) fail("a triangle around the new point lost it (flip stack)");
      int j = -1;
      if (!flippable(t, i, j)) continue;
      const uint32_t u = tris_[t].n[i];
      flip(t, i, u, j);
      ++flips;
      // After the flip t = (p, q, s) and u = (s, r, p): the edges opposite p are t's 0, u's 2.
      stack_.push_back({t, 0});
      stack_.push_back({u, 2});
    }
  }

  // Whether edge i of t is an unconstrained edge between two solid triangles that fails the
  // empty-circle test strictly; j is then its index in the neighbour.
  bool flippable(uint32_t t, int i, int& j) {
    const Tri& T = tris_[t];
    if (T.is_fixed(i) || T.ghost()) return false;
    const uint32_t u = T.n[i];
    const Tri& U = tris_[u];
    if (U.ghost()) return false;
    j = U.link(t);
    if (j < 0) fail("neighbour links are not symmetric");
    return K::incircle(pts_[T.v[0]], pts_[T.v[1]], pts_[T.v[2]], pts_[U.v[j]]) > 0;
  }

  // t = (p, q, r) with p = v[i], u = (s, r, q) with s = v[j]: becomes t = (p, q, s),
  // u = (s, r, p). The outer edges keep their neighbours and their fixed bits.
  void flip(uint32_t t, int i, uint32_t u, int j) {
    const Tri T = tris_[t], U = tris_[u];
    const uint32_t p = T.v[i], q = T.v[next3(i)], r = T.v[prev3(i)], s = U.v[j];
    const uint32_t A = T.n[next3(i)], B = T.n[prev3(i)];  // across (r, p), (p, q)
    const uint32_t C = U.n[next3(j)], D = U.n[prev3(j)];  // across (q, s), (s, r)
    const uint8_t fa = T.is_fixed(next3(i)), fb = T.is_fixed(prev3(i));
    const uint8_t fc = U.is_fixed(next3(j)), fd = U.is_fixed(prev3(j));
    put(t, {p, q, s}, {C, u, B}, static_cast<uint8_t>(fc | (fb << 2)));
    put(u, {s, r, p}, {A, t, D}, static_cast<uint8_t>(fa | (fd << 2)));
    relink(C, u, t);
    relink(A, t, u);
  }

  // ---- segments ---------------------------------------------------------------------------

  // Calls f(t) for each triangle around vertex v, counter-clockwise, until f returns true;
  // returns that triangle or kNone.
  template <class F>
  uint32_t rotate(uint32_t v, F&& f) {
    const uint32_t start = vtri_[v];
    if (start == kNone) fail("a vertex without a triangle");
    uint32_t t = start;
    const uint64_t limit = budget();
    for (uint64_t step = 0; step < limit; ++step) {
      if (f(t)) return t;
      const int i = tris_[t].index(v);
      if (i < 0) fail("a vertex's triangle does not hold it");
      t = tris_[t].n[next3(i)];
      if (t == start) return kNone;
    }
    fail("rotating around a vertex ran out of its step budget");
  }

  // The triangle and index of edge (a, b), either way round; {kNone, -1} when it is no edge.
  std::pair<uint32_t, int> find_edge(uint32_t a, uint32_t b) {
    int found = -1;
    const uint32_t t = rotate(a, [&](uint32_t t) {
      const Tri& T = tris_[t];
      const int i = T.index(a);
      if (T.v[next3(i)] == b) found = prev3(i);
      else if (T.v[prev3(i)] == b) found = next3(i);
      return found >= 0;
    });
    return {t, found};
  }

  void set_fixed(uint32_t t, int i, bool on) {
    Tri& T = tris_[t];
    const uint32_t u = T.n[i];
    const int j = tris_[u].link(t);
    const auto mask_t = static_cast<uint8_t>(1u << i), mask_u = static_cast<uint8_t>(1u << j);
    if (on) {
      T.fixed |= mask_t;
      tris_[u].fixed |= mask_u;
    } else {
      T.fixed &= static_cast<uint8_t>(~mask_t);
      tris_[u].fixed &= static_cast<uint8_t>(~mask_u);
    }
  }

  std::string segment_name(uint32_t s) const {
    if (s == kNone) return "a segment";
    const auto [i, j] = input_.segments[s];
    auto at = [&](uint32_t k) {
      return "(" + shortest(pts_[k].x) + ", " + shortest(pts_[k].y) + ")";
    };
    return "segment " + std::to_string(s) + " (points " + std::to_string(i) + " " + at(i) +
           " and " + std::to_string(j) + " " + at(j) + ")";
  }

  static std::string shortest(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
  }

  void warn(const std::string& what) const {
    if (options_.warn) options_.warn("cdt: " + what);
  }

  struct Piece {
    uint32_t a, b, owner;
  };

  // The pairs of input segments (edge_key of their numbers) whose crossing has been made, at a
  // Steiner point or at a vertex it snapped to: both chains pass through it. Two segments cross
  // at most once, so a later crossing of their pieces is one the rounding made (cross()).
  // `partners` lists, per segment, those it has crossed: a segment on the same line as one of
  // them (collinear segments, overlapping or not) crosses it at that same point.
  struct CrossedPairs {
    std::unordered_set<uint64_t> pairs;
    std::unordered_map<uint32_t, std::vector<uint32_t>> partners;
    void add(uint32_t s1, uint32_t s2) {
      if (!pairs.insert(edge_key(s1, s2)).second) return;
      partners[s1].push_back(s2);
      partners[s2].push_back(s1);
    }
  };

  void insert_segments() {
    std::vector<Piece> pieces;
    const std::size_t n = input_.points.size();
    for (uint32_t s = 0; s < input_.segments.size(); ++s) {
      const auto [i, j] = input_.segments[s];
      if (i >= n || j >= n) fail("segment " + std::to_string(s) + " has an index out of range");
      const uint32_t a = rep_[i], b = rep_[j];
      if (a == b) {
        ++stats_.dropped;
        warn("dropped zero-length " + segment_name(s));
        continue;
      }
      pieces.push_back({a, b, s});
    }
    // Repeats: the same pair of distinct points again (either way round).
    std::vector<std::pair<uint64_t, uint32_t>> keyed;
    for (std::size_t k = 0; k < pieces.size(); ++k)
      keyed.push_back({edge_key(pieces[k].a, pieces[k].b), static_cast<uint32_t>(k)});
    std::sort(keyed.begin(), keyed.end());
    std::vector<uint8_t> repeat(pieces.size(), 0);
    for (std::size_t k = 1; k < keyed.size(); ++k)
      if (keyed[k].first == keyed[k - 1].first) {
        repeat[keyed[k].second] = 1;
        ++stats_.dropped;
        warn("dropped " + segment_name(pieces[keyed[k].second].owner) + ", a repeat of " +
             segment_name(pieces[keyed[k - 1].second].owner));
      }
    CrossedPairs crossed;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (repeat[k]) continue;
      ++stats_.segments;
      insert_segment(pieces[k], crossed);
    }
  }

  void insert_segment(Piece first, CrossedPairs& crossed) {
    work_.clear();
    work_.push_back(first);
    const uint64_t m = input_.segments.size();
    const uint64_t limit = 64 * (m + 1) * (m + 1) + 16 * budget();
    uint64_t steps = 0;
    while (!work_.empty()) {
      const Piece piece = work_.back();
      work_.pop_back();
      if (++steps > limit) fail("inserting " + segment_name(first.owner) +
                                " ran out of its step budget (pieces)");
      if (piece.a != piece.b) insert_piece(piece, crossed);
    }
  }

  void fix(uint32_t a, uint32_t b, uint32_t owner) {
    const auto [t, i] = find_edge(a, b);
    if (t == kNone) fail("a forced segment is not an edge");
    set_fixed(t, i, true);
    owner_.try_emplace(edge_key(a, b), owner);
  }

  void insert_piece(const Piece& piece, CrossedPairs& crossed) {
    const uint32_t a = piece.a, b = piece.b;
    const Point &pa = pts_[a], &pb = pts_[b];
    // The triangle at a whose corner holds the direction to b.
    uint32_t on_segment = kNone;  // a vertex on the open segment
    bool is_edge = false;
    int exit = -1;
    const uint32_t t0 = rotate(a, [&](uint32_t t) {
      const Tri& T = tris_[t];
      if (T.ghost()) return false;
      const int i = T.index(a);
      const uint32_t q = T.v[next3(i)], r = T.v[prev3(i)];
      if (q == b || r == b) return is_edge = true;
      const int oq = K::orient2d(pa, pb, pts_[q]), or_ = K::orient2d(pa, pb, pts_[r]);
      if (oq == 0 && same_side_of(pa, pb, pts_[q])) return on_segment = q, true;
      if (or_ == 0 && same_side_of(pa, pb, pts_[r])) return on_segment = r, true;
      if (oq < 0 && or_ > 0) return exit = i, true;
      return false;
    });
    if (is_edge) return fix(a, b, piece.owner);
    if (on_segment != kNone) return split_piece(piece, on_segment);
    if (t0 == kNone || exit < 0) fail("no triangle at a vertex holds the direction of a segment");
    // The walk: each crossed edge, as its two vertices.
    crossed_.clear();
    uint32_t t = t0;
    int e = exit;
    const uint64_t limit = budget();
    for (uint64_t step = 0;; ++step) {
      if (step > limit) fail("walking along a segment ran out of its step budget");
      const Tri& T = tris_[t];
      const uint32_t x = T.v[next3(e)], y = T.v[prev3(e)];  // x right of a->b, y left
      if (T.is_fixed(e)) return cross(piece, x, y, crossed);
      crossed_.push_back({x, y});
      const uint32_t u = T.n[e];
      const Tri& U = tris_[u];
      if (U.ghost()) fail("a segment walked out of the hull");
      const int j = U.link(t);
      const uint32_t s = U.v[j];
      if (s == b) break;
      const int os = K::orient2d(pa, pb, pts_[s]);
      if (os == 0) return split_piece(piece, s);
      // U = (s, y, x): the next crossed edge is (s, y) when s is right, (x, s) when left.
      e = os < 0 ? prev3(j) : next3(j);
      t = u;
    }
    force(piece);
  }

  void split_piece(const Piece& piece, uint32_t v) {
    work_.push_back({v, piece.b, piece.owner});
    work_.push_back({piece.a, v, piece.owner});
  }

  // (c, d) stops being a constraint (its pieces through a crossing replace it). It may not be
  // locally Delaunay, and nothing else would test it when the crossing's point lands outside
  // its two triangles or snaps to a vertex and the edge survives beside the pieces: test it now.
  void unfix(uint32_t c, uint32_t d) {
    const auto [t, i] = find_edge(c, d);
    if (t == kNone) fail("a crossed constraint is not an edge");
    set_fixed(t, i, false);
    owner_.erase(edge_key(c, d));
    stack_.clear();
    stack_.push_back({t, i});
    legalize_all();
  }

  // Representable doubles from x to y (order_bits is monotone and gapless on finite doubles).
  static uint64_t ulps_apart(double x, double y) {
    const uint64_t a = order_bits(x), b = order_bits(y);
    return a > b ? a - b : b - a;
  }

  // How far q is from p in steps of `unit`: the Chebyshev distance, rounded up (saturated when
  // it does not fit, or is not finite).
  static uint64_t steps_apart(const Point& p, const Point& q, double unit) {
    const double d = std::max(std::abs(p.x - q.x), std::abs(p.y - q.y));
    const double steps = std::ceil(d / unit);
    return steps < 0x1p63 ? static_cast<uint64_t>(steps) : std::numeric_limits<uint64_t>::max();
  }

  // Whether w lies within 2^-41 of their largest |coordinate| plus 2^-1061 (about half the
  // checks' tolerance T = 2^-40·M + 2^-1060) of the segment [p, q], in doubles scaled by a power
  // of two to that coordinate (coordinates far smaller may underflow, which only moves them
  // onto 0 at that scale; a choice, not a sign the topology rests on).
  static bool near_at_own_scale(const Point& w, const Point& p, const Point& q) {
    const double m = std::max({std::abs(w.x), std::abs(w.y), std::abs(p.x), std::abs(p.y),
                               std::abs(q.x), std::abs(q.y)});
    if (!(m > 0) || !std::isfinite(m)) return true;
    const int e = std::ilogb(m);
    auto s = [e](const Point& r) { return Point{std::ldexp(r.x, -e), std::ldexp(r.y, -e)}; };
    return distance_to_piece(s(w), s(p), s(q)) <= 0x1p-41 + std::ldexp(0x1p-1061, -e);
  }

  // The distance from w to the segment [p, q] (to its nearer end beyond either end, or when it
  // has length 0), in doubles: callers scale the points first so that no product overflows.
  static double distance_to_piece(const Point& w, const Point& p, const Point& q) {
    const double dx = q.x - p.x, dy = q.y - p.y, len2 = dx * dx + dy * dy;
    const double t = ((w.x - p.x) * dx + (w.y - p.y) * dy) / len2;
    if (!(t > 0)) return std::hypot(w.x - p.x, w.y - p.y);
    if (!(t < 1)) return std::hypot(w.x - q.x, w.y - q.y);
    return std::abs(dx * (w.y - p.y) - dy * (w.x - p.x)) / std::sqrt(len2);
  }

  // One ulp of the largest |coordinate| of the points: the coarsest spacing of doubles among
  // them, the precision the input has at this scale (the smallest subnormal at least).
  static double rounding_unit(std::initializer_list<const Point*> points) {
    double big = 0;
    for (const Point* q : points) big = std::max({big, std::abs(q->x), std::abs(q->y)});
    const double below = std::nextafter(big, 0.0);
    return big > 0 ? std::max(big - below, std::numeric_limits<double>::denorm_min())
                   : std::numeric_limits<double>::denorm_min();
  }

  // The piece crosses the fixed edge (c, d): both are split at the rounded intersection, or at
  // an end of either when the rounded point is within kSnapUlps ulps of it in both coordinates,
  // an ulp being that of the larger |coordinate| of the two points (a crossing that close to an
  // end is that end moved by rounding; a new vertex there would only make slivers that no
  // refinement in doubles can mend. Counted in each coordinate's own ulps, a slanted segment
  // ending 2 ulps past another near (1.19, 11.2) crossed it 6 ulps of x from its end, and
  // refine left 1e-5 degree triangles at that 10-ulp edge: pslg-near-crossing, --convex-hull).
  // But neither coordinate may move by more than kOwnUlps of its own ulps: a coordinate far
  // smaller than the other has features at its own finer scale, which the snap would erase
  // (fuzz_cdt: a y of 1e105 moved by 1e139 beside an x of 4e155, and a chain broke). The apexes
  // of the two triangles on (c, d) are candidates too (below). Snapping to c or d bends the piece
  // through it; to a or b, the edge; to an apex, both.
  // A Steiner point is made only at the first crossing of two input segments that cross (every
  // later one is induced, below), or at an induced crossing whose nearest end is far from the
  // other piece at its own scale (below): at most one per pair of input segments, whatever the
  // rounding.
  static constexpr uint64_t kSnapUlps = 4, kOwnUlps = 1024;

  void cross(const Piece& piece, uint32_t c, uint32_t d, CrossedPairs& crossed) {
    const auto it = owner_.find(edge_key(c, d));
    const uint32_t other = it == owner_.end() ? kNone : it->second;
    const Point &pa = pts_[piece.a], &pb = pts_[piece.b], &pc = pts_[c], &pd = pts_[d];
    const Point x = K::intersection(pa, pb, pc, pd);
    if (!options_.allow_steiner)
      throw InputError("", 0,
                       segment_name(piece.owner) + " and " + segment_name(other) +
                           " cross near (" + shortest(x.x) + ", " + shortest(x.y) +
                           "), and Steiner points are not allowed (--no-steiner)");
    if (!std::isfinite(x.x) || !std::isfinite(x.y))
      fail("the intersection of two crossing segments is not finite");
    // Besides the ends, the apexes of the two triangles on (c, d): a vertex that close to the
    // crossed edge is one the crossing can round to (three segments through one input vertex,
    // one of them bent by an earlier crossing, crossed another 1 ulp from it, and the Steiner
    // point there was in no chain the check could trace: fuzz_cdt_differential).
    uint32_t beside[2] = {kNone, kNone};
    if (const auto [t, i] = find_edge(c, d); t != kNone) {
      beside[0] = tris_[t].v[i];
      const Tri& u = tris_[tris_[t].n[i]];
      beside[1] = u.v[u.link(t)];
    }
    uint32_t snap = kNone;
    uint64_t nearest = kSnapUlps + 1;
    for (uint32_t v : {piece.a, piece.b, c, d, beside[0], beside[1]}) {
      if (v == kNone || v == kGhost) continue;
      const Point& w = pts_[v];
      if (ulps_apart(x.x, w.x) > kOwnUlps || ulps_apart(x.y, w.y) > kOwnUlps) continue;
      const uint64_t apart = steps_apart(x, w, rounding_unit({&x, &w}));
      if (apart < nearest) nearest = apart, snap = v;
    }
    // An induced crossing (the input segments do not cross, or their crossing is made already;
    // a piece bent by an earlier rounding crosses anyway) lies in the sliver between a piece and
    // its segment: one of the two pieces has an end within the sliver's width of the other's
    // line, however far along the crossing is. That end is taken as the crossing, and the other
    // piece bends through it. A new Steiner point there would bend the other piece in turn:
    // nearly parallel segments then cascade (7.8·10^5 vertices from 10^3 points before this
    // rule; and three nearly parallel segments crossing each other near one point, a subnormal
    // ulp wide, made a new crossing of the same two pieces at every Steiner point, without end:
    // corpus/fuzz_cdt/fuzz-54ca95458350ef7a.poly).
    const uint64_t pair = edge_key(piece.owner, other);
    const bool again = crossed.pairs.count(pair) > 0;
    // The exact crossing point of two lines is one point: if a segment on the line of one has
    // crossed the other, so has this pair, there (three segments at one crossing, two of them
    // collinear: rounded from different pieces the two crossings fell 5 ulps apart, and the
    // refiner's shells around both cascaded into hundreds of vertices within 1e-9:
    // corpus/fuzz_refine/fuzz-collinear-crossing-5664635f8b17.poly).
    const uint32_t same_line = again ? kNone : crossed_on_the_same_line(piece.owner, other, crossed);
    const bool induced = again || same_line != kNone || !originals_cross(piece.owner, other);
    if (snap == kNone && induced) {
      // Distances in doubles, scaled by one power of two so that no product overflows (any
      // finite double is valid input): they only choose; every sign after this is exact.
      double big = 0;
      for (const Point* q : {&pa, &pb, &pc, &pd})
        big = std::max({big, std::abs(q->x), std::abs(q->y)});
      int exponent = 0;
      std::frexp(big, &exponent);
      auto scaled = [&](const Point& q) {
        return Point{std::ldexp(q.x, -exponent), std::ldexp(q.y, -exponent)};
      };
      // Distance to the piece, not its line: an end far along the line's extension (nearly
      // collinear segments) is no crossing of the piece.
      auto off_line = [&](uint32_t v, const Point& p0, const Point& q0) {
        return distance_to_piece(scaled(pts_[v]), scaled(p0), scaled(q0));
      };
      // off_line is finite for any finite input (the scaled coordinates are at most 1 and a
      // zero length takes the distance to the end), so an induced crossing always snaps.
      double best = std::numeric_limits<double>::infinity();
      for (uint32_t v : {piece.a, piece.b, c, d}) {
        const double off = v == c || v == d ? off_line(v, pa, pb) : off_line(v, pc, pd);
        if (snap == kNone || off < best) best = off, snap = v;
      }
      nearest = steps_apart(x, pts_[snap], rounding_unit({&x, &pts_[snap]}));
      // The nearest end may still be far from the other piece at its own scale: scaled by the
      // largest coordinate of all four ends, coordinates 10^600 smaller vanish. An end 1.3e-315
      // from a subnormal segment, where the checks' tolerance is 8e-320, was taken beside
      // pieces near 5e303, and the segment was lost (corpus/fuzz_cdt/fuzz-far-induced-a442409f
      // .poly). Such a crossing of two segments that do not cross gets a Steiner point, once per
      // pair: a later crossing of the pair is `again` and snaps.
      const bool on_cd = snap == c || snap == d;
      if (!again && same_line == kNone &&
          !near_at_own_scale(pts_[snap], on_cd ? pa : pc, on_cd ? pb : pd)) {
        warn(segment_name(piece.owner) + " and " + segment_name(other) +
             " do not cross, but a piece of one, bent at a rounded intersection, crosses the "
             "other beyond 2^-41 of their coordinates from every end: a Steiner point is made "
             "there, the pair's one");
        snap = kNone;
        // The pair only, not `partners`: crossed_on_the_same_line takes partners for segments
        // that cross where their lines meet, and these do not.
        crossed.pairs.insert(pair);
        ++stats_.induced;
      }
    }
    if (!induced) crossed.add(piece.owner, other);
    if (snap != kNone) {
      ++stats_.snapped;
      if (induced) ++stats_.induced;
      warn(segment_name(piece.owner) + " and " + segment_name(other) +
           (again ? " cross at a vertex already, but a piece of one, bent at a rounded "
                    "intersection, crosses the other again"
            : same_line != kNone
                ? " cross where " + segment_name(same_line) +
                      ", on the same line as one of them, crosses the other already"
            : induced ? " do not cross, but a piece of one, bent at a rounded intersection, "
                        "crosses the other"
                      : " cross") +
           " within " + std::to_string(nearest) + " ulps of vertex " + std::to_string(snap) +
           ", which is taken as their crossing");
      if (snap == c || snap == d) return split_piece(piece, snap);
      unfix(c, d);
      work_.push_back({c, snap, other});
      work_.push_back({snap, d, other});
      if (snap == piece.a || snap == piece.b)
        work_.push_back(piece);
      else
        split_piece(piece, snap);  // an apex beside (c, d): both bend through it
      return;
    }
    unfix(c, d);
    pts_.push_back(x);
    vtri_.push_back(kNone);
    const uint32_t id = static_cast<uint32_t>(pts_.size() - 1);
    const uint32_t s = insert_point(id, stats_.segment_flips);
    if (s != id) {  // the rounded point is an existing vertex: no new point
      pts_.pop_back();
      vtri_.pop_back();
    } else {
      ++stats_.steiner;
    }
    work_.push_back({c, s, other});
    work_.push_back({s, d, other});
    work_.push_back({s, piece.b, piece.owner});
    work_.push_back({piece.a, s, piece.owner});
  }

  // A segment on the line of s1 that has crossed s2, or on the line of s2 that has crossed s1;
  // kNone if none (or either is not an input segment).
  uint32_t crossed_on_the_same_line(uint32_t s1, uint32_t s2, const CrossedPairs& crossed) const {
    if (s1 == kNone || s2 == kNone) return kNone;
    auto on_line_of = [&](uint32_t u, uint32_t s) {
      const Point &a = pts_[input_.segments[s][0]], &b = pts_[input_.segments[s][1]];
      return K::orient2d(a, b, pts_[input_.segments[u][0]]) == 0 &&
             K::orient2d(a, b, pts_[input_.segments[u][1]]) == 0;
    };
    for (auto [s, other] : {std::pair{s1, s2}, std::pair{s2, s1}}) {
      const auto it = crossed.partners.find(other);
      if (it == crossed.partners.end()) continue;
      for (uint32_t u : it->second)
        if (u != s && on_line_of(u, s)) return u;
    }
    return kNone;
  }

  bool originals_cross(uint32_t s1, uint32_t s2) const {
    if (s1 == kNone || s2 == kNone) return true;
    const Point &a = pts_[input_.segments[s1][0]], &b = pts_[input_.segments[s1][1]];
    const Point &c = pts_[input_.segments[s2][0]], &d = pts_[input_.segments[s2][1]];
    return K::orient2d(a, b, c) * K::orient2d(a, b, d) < 0 &&
           K::orient2d(c, d, a) * K::orient2d(c, d, b) < 0;
  }

  // No vertex on the open piece and no constraint across it: Sloan's flips make it an edge.
  void force(const Piece& piece) {
    const uint32_t a = piece.a, b = piece.b;
    const Point &pa = pts_[a], &pb = pts_[b];
    std::deque<std::pair<uint32_t, uint32_t>> queue(crossed_.begin(), crossed_.end());
    std::vector<std::pair<uint32_t, uint32_t>> made;
    // Sloan's swaps end with the segment an edge, after O(k²) flips for k crossed edges; an edge
    // whose quadrilateral is not convex waits its turn, up to k times per flip.
    const uint64_t k = queue.size();
    const uint64_t flip_limit = 4 * (k + 2) * (k + 2) + 64, pop_limit = flip_limit * (k + 2);
    uint64_t flips = 0;
    for (uint64_t step = 0; !queue.empty(); ++step) {
      if (step > pop_limit || flips > flip_limit)
        fail("forcing " + segment_name(piece.owner) + " ran out of its step budget");
      const auto [q, r] = queue.front();
      queue.pop_front();
      const auto [t, i] = find_edge(q, r);
      if (t == kNone) fail("a crossed edge disappeared while forcing a segment");
      const uint32_t u = tris_[t].n[i];
      const int j = tris_[u].link(t);
      const uint32_t p = tris_[t].v[i], s = tris_[u].v[j];
      const int oq = K::orient2d(pts_[p], pts_[s], pts_[q]);
      const int or_ = K::orient2d(pts_[p], pts_[s], pts_[r]);
      if (oq * or_ >= 0) {  // not strictly convex: its turn comes again
        queue.push_back({q, r});
        continue;
      }
      flip(t, i, u, j);
      ++stats_.segment_flips;
      ++flips;
      if ((p == a && s == b) || (p == b && s == a)) continue;
      const int op = K::orient2d(pa, pb, pts_[p]), os = K::orient2d(pa, pb, pts_[s]);
      if (op * os < 0)
        queue.push_back({p, s});
      else
        made.push_back({p, s});
    }
    fix(a, b, piece.owner);
    // Restore (I2): every edge of every triangle at a new edge or at the segment.
    stack_.clear();
    made.push_back({a, b});
    for (const auto& [p, s] : made) {
      const auto [t, i] = find_edge(p, s);
      if (t == kNone) continue;  // flipped again already
      const uint32_t u = tris_[t].n[i];
      for (int e = 0; e < 3; ++e) stack_.push_back({t, e}), stack_.push_back({u, e});
    }
    legalize_all();
  }

  // Lawson on any set of edges: a flip queues its quadrilateral's four outer edges. `flipped`,
  // when given, receives both triangles of every flip (refine re-examines them).
  void legalize_all(std::vector<uint32_t>* flipped = nullptr) {
    const uint64_t limit = budget() * 8;
    uint64_t steps = 0;
    while (!stack_.empty()) {
      const auto [t, i] = stack_.back();
      stack_.pop_back();
      if (++steps > limit) fail("restoring the constrained Delaunay property ran out of its budget");
      int j = -1;
      if (!flippable(t, i, j)) continue;
      const uint32_t u = tris_[t].n[i];
      flip(t, i, u, j);
      ++stats_.segment_flips;
      stack_.insert(stack_.end(), {{t, 0}, {t, 2}, {u, 0}, {u, 2}});
      if (flipped) flipped->insert(flipped->end(), {t, u});
    }
  }

  // ---- holes, exterior, output ------------------------------------------------------------

  void eat() {
    eaten_.assign(tris_.size(), 0);
    std::vector<uint32_t> todo;
    if (!options_.keep_convex_hull && !input_.segments.empty())
      for (uint32_t g = 0; g < tris_.size(); ++g) {
        const Tri& G = tris_[g];
        const int k = G.index(kGhost);
        if (k >= 0 && !G.is_fixed(k)) todo.push_back(G.n[k]);
      }
    for (const Point& h : input_.holes) {
      if (!std::isfinite(h.x) || !std::isfinite(h.y)) continue;
      const Location at = locate(h, last_);
      if (at.kind == Location::outside) continue;
      uint32_t t = at.t;
      if (tris_[t].ghost()) t = tris_[t].n[tris_[t].index(kGhost)];  // a vertex on the hull
      todo.push_back(t);
    }
    while (!todo.empty()) {
      const uint32_t t = todo.back();
      todo.pop_back();
      if (eaten_[t]) continue;
      eaten_[t] = 1;
      ++stats_.eaten;
      const Tri& T = tris_[t];
      for (int i = 0; i < 3; ++i)
        if (!T.is_fixed(i) && !eaten_[T.n[i]] && !tris_[T.n[i]].ghost()) todo.push_back(T.n[i]);
    }
  }

  void output(Mesh& mesh) {
    for (std::size_t v = input_.points.size(); v < pts_.size(); ++v) mesh.vertices.push_back(pts_[v]);
    for (uint32_t t = 0; t < tris_.size(); ++t) {
      const Tri& T = tris_[t];
      if (T.ghost() || eaten_[t]) continue;
      mesh.triangles.push_back({T.v[0], T.v[1], T.v[2]});
      for (int i = 0; i < 3; ++i) {
        if (!T.is_fixed(i)) continue;
        const uint32_t u = T.n[i];
        if (tris_[u].ghost() || eaten_[u] || t < u)
          mesh.segments.push_back({T.v[next3(i)], T.v[prev3(i)]});
      }
    }
  }

  const Input& input_;
  const Options& options_;
  CdtStats& stats_;
  std::vector<Point> pts_;       // vertex coordinates: the input points, then Steiner points
  std::vector<uint32_t> rep_;    // per input point: its first copy
  std::vector<uint32_t> vtri_;   // per vertex: a triangle holding it (kNone: not inserted)
  std::vector<Tri> tris_;
  std::vector<uint8_t> eaten_;
  std::unordered_map<uint64_t, uint32_t> owner_;  // fixed edge -> the input segment it is on
  std::vector<std::pair<uint32_t, int>> stack_;
  std::vector<Piece> work_;
  std::vector<std::pair<uint32_t, uint32_t>> crossed_;
  uint32_t last_ = 0;
  uint64_t rng_ = 0x9e3779b97f4a7c15ULL;
};

}  // namespace circumspect::impl::cdt_detail
