#pragma once
// dnc: Guibas and Stolfi's divide and conquer (ACM TOG 4(2), 1985) on the quad-edge structure.
// The templates are here so that dnc.cpp instantiates them for the three kernels and the tests
// for kernels of their own (one that lies, to reach the step budgets).
//
// Outline. The distinct points are split recursively into two parts such that every point of
// the first precedes every point of the second in a lexicographic order (x, y) or (y, -x), down
// to parts of 2 or 3 points, which are triangulated directly; two triangulated parts are merged
// with the "rising bubble": from the lower common tangent upwards, each step picks the next
// cross edge from the left and right candidates by exact incircle tests, deleting the edges of
// either part that stop being Delaunay. At the end every face but the outer one is a triangle.
//
// Cuts alternate between vertical and horizontal (Dwyer 1987; Shewchuk's Triangle does the
// same): the points are ordered along a quadtree of square cells (a Morton code, radix sorted),
// and a part is cut where its cells split, so parts stay roughly square and a merge seam crosses
// few triangles. Kept because it measured faster than the vertical cuts of the original (same
// code otherwise, 10^6 points, CPU time, best of 4 on a loaded 2-core machine):
//   uniform  vertical 1314 ns/point, 64.7 predicate calls/point; alternating 707 ns, 17.4 calls
//   grid     vertical  724 ns/point, 21.9 predicate calls/point; alternating 614 ns, 11.5 calls
// A horizontal cut is a vertical one in the frame turned a quarter clockwise, (x, y) -> (y, -x):
// orientation and incircle signs are invariant under that rotation, so the merge code is the
// same; only "which hull vertex comes first" depends on the frame, and `reframe` walks the hull
// to hand a part's extremes to a parent that cut the other way.
//
// Degenerate input:
//  - duplicates are removed before anything else; the lowest input index survives.
//  - equal coordinates: a cut is by the lexicographic order of its frame, (x, y) or (y, -x),
//    which is a cut by a line turned infinitesimally from the axis; the merge needs no more.
//  - collinear parts: a collinear 3-point base case is a chain of two edges, and the merge of
//    two chains whose points are all collinear finds no valid candidate and keeps just the
//    joining edge. A chain has only the outer face, so all-collinear input gives no triangles.
//  - cocircular points: an incircle of 0 is "not inside" everywhere, so the choices are
//    consistent and the result is one of the Delaunay triangulations.
//  - every sign comes from the kernel K; coordinates are only compared or quantised into cells
//    (a monotone map, used to choose cuts, never to decide a sign).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"

namespace circumspect::impl::dnc_detail {

using Edge = uint32_t;  // a directed edge record: 4·quad + r; r = 0, 2 primal, r = 1, 3 dual

// The quad-edge structure in index arrays. Quad q holds the four records 4q..4q+3 (e, e.rot,
// e.sym, e.rot⁻¹), so rot and sym are index arithmetic. Each record stores its onext; the two
// primal records store their origin (a position in the ordered point array). One 24-byte record
// per quad keeps what a splice or a walk touches together.
struct Quad {
  Edge next[4];
  uint32_t org[2];  // org[0]: origin of 4q; org[1]: origin of 4q+2, the destination of 4q
};

class QuadEdges {
 public:
  static Edge rot(Edge e) { return (e & ~3u) | ((e + 1) & 3u); }
  static Edge rotinv(Edge e) { return (e & ~3u) | ((e + 3) & 3u); }
  static Edge sym(Edge e) { return e ^ 2u; }

  Edge onext(Edge e) const { return q_[e >> 2].next[e & 3]; }
  Edge oprev(Edge e) const { return rot(onext(rot(e))); }
  Edge lnext(Edge e) const { return rot(onext(rotinv(e))); }
  // The edge after e counter-clockwise around e's right face; it leaves e's destination.
  Edge rprev(Edge e) const { return onext(sym(e)); }
  uint32_t org(Edge e) const { return q_[e >> 2].org[(e >> 1) & 1]; }
  uint32_t dest(Edge e) const { return org(sym(e)); }

  static constexpr std::size_t kMaxQuads = std::size_t{1} << 30;
  void reserve(std::size_t quads) { q_.reserve(quads); }
  std::size_t quads() const { return q_.size(); }

  // For the final scan only, once no origin is read as a point any more: positions are below
  // 2^28 (run checks), so the top bit of an origin can mark its record, and ~0 marks a quad on
  // the free list.
  static constexpr uint32_t kMarked = 1u << 31, kFree = ~0u;
  uint32_t raw_org(Edge e) const { return q_[e >> 2].org[(e >> 1) & 1]; }
  void mark(Edge e) { q_[e >> 2].org[(e >> 1) & 1] |= kMarked; }
  void mark_free_quads() {
    for (uint32_t q : free_) q_[q].org[0] = q_[q].org[1] = kFree;
  }

  // A new isolated edge a → b: alone in its onext rings, one face on both sides.
  Edge make_edge(uint32_t a, uint32_t b) {
    uint32_t q;
    if (!free_.empty()) {
      q = free_.back();
      free_.pop_back();
    } else {
      // Exact arithmetic keeps at most 3n - 6 edges alive (the graph stays planar); only a
      // kernel that contradicts itself can ask for more quads than 32-bit records can name.
      if (q_.size() >= kMaxQuads) [[unlikely]]
        throw std::runtime_error("dnc: more than 2^30 edges; the kernel contradicts itself");
      q = static_cast<uint32_t>(q_.size());
      q_.emplace_back();
    }
    const Edge e = 4 * q;
    q_[q] = Quad{{e, e + 3, e + 2, e + 1}, {a, b}};
    return e;
  }

  // Guibas-Stolfi splice: exchanges the onext rings of a and b, and of their duals.
  void splice(Edge a, Edge b) {
    const Edge alpha = rot(onext(a)), beta = rot(onext(b));
    std::swap(ref(a), ref(b));
    std::swap(ref(alpha), ref(beta));
  }

  // A new edge from a's destination to b's origin; a, the new edge and b then follow each other
  // around one face (the new edge has a's left face on its left).
  Edge connect(Edge a, Edge b) {
    const Edge e = make_edge(dest(a), org(b));
    splice(e, lnext(a));
    splice(sym(e), b);
    return e;
  }

  // Detaches e from both rings and recycles its quad. The records keep valid indices, so a stale
  // handle (possible only with a kernel that contradicts itself) never reads out of bounds.
  void remove(Edge e) {
    splice(e, oprev(e));
    splice(sym(e), oprev(sym(e)));
    free_.push_back(e >> 2);
  }

 private:
  Edge& ref(Edge e) { return q_[e >> 2].next[e & 3]; }
  std::vector<Quad> q_;
  std::vector<uint32_t> free_;
};

// Every loop that walks or grows the structure counts its steps against a limit that exact
// arithmetic never reaches: a merge of m points walks at most m hull vertices, adds at most 3m
// cross edges and deletes at most the 3m edges of its parts; 16m + 64 is far above all of them.
// A kernel that contradicts itself can make a walk cycle, and that becomes this error, not a hang.
struct Budget {
  const char* loop;
  std::size_t points;
  std::size_t limit;
  std::size_t steps = 0;
  Budget(const char* l, std::size_t m) : loop(l), points(m), limit(16 * m + 64) {}
  void step() {
    if (++steps > limit) [[unlikely]]
      exhausted();
  }
  [[noreturn]] void exhausted() const {
    throw std::runtime_error("dnc: step budget of " + std::to_string(limit) +
                             " exhausted in the " + loop + " of a part of " +
                             std::to_string(points) + " points");
  }
};

// The lexicographic order a cut is made in. vertical: (x, y); horizontal: (y, -x), which is
// (x, y) in the frame turned a quarter clockwise (a proper rotation: signs are unchanged).
enum class Frame : uint8_t { vertical, horizontal };

inline bool precedes(Frame f, const Point& a, const Point& b) {
  if (f == Frame::vertical) return a.x < b.x || (a.x == b.x && a.y < b.y);
  return a.y < b.y || (a.y == b.y && a.x > b.x);
}

// The two hull edges a triangulated part hands to its parent, in the parent's frame: `left`
// leaves the first point with the outer face on its right (counter-clockwise along the hull);
// `right` leaves the last point with the outer face on its left (clockwise along the hull).
struct Hull {
  Edge left, right;
};

// The distinct points in the order the recursion consumes them: by quadtree cell (the Morton
// code of a cell of `Cells` below, `bits` bits per axis), and within a cell by (x, y).
struct Ordered {
  std::vector<Point> p;
  std::vector<uint32_t> id;   // input index of p[i]
  std::vector<uint32_t> key;  // Morton code of p[i]'s cell
  int bits = 1;
};

// The Morton code of cell (cx, cy), each below 2^16: bit 2j+1 is bit j of cx, bit 2j that of cy.
inline uint32_t morton(uint32_t cx, uint32_t cy) {
  auto spread = [](uint32_t v) {
    v &= 0xFFFFu;
    v = (v | (v << 8)) & 0x00FF00FFu;
    v = (v | (v << 4)) & 0x0F0F0F0Fu;
    v = (v | (v << 2)) & 0x33333333u;
    v = (v | (v << 1)) & 0x55555555u;
    return v;
  };
  return (spread(cx) << 1) | spread(cy);
}

// About 4m cells for m points: few cells hold more than one point, and keys stay short.
inline int cell_bits(std::size_t m) {
  int bits = 2;
  while (bits < 16 && (std::size_t{1} << (2 * bits)) < 4 * m) ++bits;
  return bits;
}

// The quadtree cells of a bounding box, 2^bits a side: c(v) = floor((v - min) / span · 2^bits)
// clamped to [0, 2^bits - 1], one span (the larger side) for both axes so that cells are square.
// Every step is a rounded monotone operation, so c is monotone: c(a) < c(b) implies a < b, which
// is what makes a cut between cells a strict cut in that coordinate, and so a lexicographic one.
// Dividing by the span (rather than multiplying by its reciprocal) keeps a subnormal span usable.
// When a side overflows (coordinates near ±DBL_MAX) everything is halved first: v/2 - min/2.
// Keys are computed once and stored, and no step is an a·b + c a compiler could fuse, except
// v·0.5 - min/2 in the halved case, where the span is at least 2^1021 and a fused rounding
// cannot move a cell.
class Cells {
 public:
  template <class It>
  Cells(It first, It last, std::size_t m) : bits_(cell_bits(m)) {
    double xmin = first->x, xmax = xmin, ymin = first->y, ymax = ymin;
    for (It i = first; i != last; ++i) {
      xmin = std::min(xmin, i->x);
      xmax = std::max(xmax, i->x);
      ymin = std::min(ymin, i->y);
      ymax = std::max(ymax, i->y);
    }
    halved_ = !std::isfinite(xmax - xmin) || !std::isfinite(ymax - ymin);
    const double f = halved_ ? 0.5 : 1.0;
    xmin_ = xmin * f;
    ymin_ = ymin * f;
    span_ = std::max(xmax * f - xmin_, ymax * f - ymin_);
    side_ = double(uint32_t{1} << bits_);
  }
  int bits() const { return bits_; }
  uint32_t key(const Point& q) const { return morton(cell(q.x, xmin_), cell(q.y, ymin_)); }

 private:
  uint32_t cell(double v, double min) const {
    if (!(span_ > 0)) return 0;
    const double t = halved_ ? v * 0.5 - min : v - min;  // in [0, span]
    const double u = t / span_ * side_;                   // in [0, side]
    return u >= side_ - 1 ? uint32_t(side_) - 1 : static_cast<uint32_t>(u);
  }
  int bits_;
  bool halved_;
  double xmin_, ymin_, span_, side_;
};

// `scratch` is the output's triangle array, used first as the two buffers of the radix sort:
// its pages are touched once for both uses (a fresh page costs more here than the sort does).
inline Ordered order_points(const std::vector<Point>& pts, std::vector<Triangle>& scratch) {
  const std::size_t n = pts.size();
  Ordered o;
  if (n == 0) return o;
  const Cells cells(pts.begin(), pts.end(), n);
  o.bits = cells.bits();

  // LSD radix sort of the records {key, index, -} on the key, 11 bits a digit; stable, so equal
  // keys keep increasing input index. A digit that is the same for every point is skipped.
  scratch.assign(2 * n, Triangle{});
  Triangle* a = scratch.data();
  Triangle* b = a + n;
  const int digits = (2 * o.bits + 10) / 11;
  constexpr uint32_t kMask = 0x7FF;
  std::vector<uint32_t> hist(3 * 2048, 0);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t key = cells.key(pts[i]);
    a[i] = {key, i, 0};
    for (int d = 0; d < digits; ++d) ++hist[d * 2048 + ((key >> (11 * d)) & kMask)];
  }
  for (int d = 0; d < digits; ++d) {
    uint32_t* h = &hist[d * 2048];
    const int shift = 11 * d;
    if (h[(a[0][0] >> shift) & kMask] == n) continue;
    uint32_t sum = 0;
    for (int k = 0; k < 2048; ++k) {
      const uint32_t c = h[k];
      h[k] = sum;
      sum += c;
    }
    for (std::size_t i = 0; i < n; ++i) b[h[(a[i][0] >> shift) & kMask]++] = a[i];
    std::swap(a, b);
  }

  // Within a run of equal keys: by (x, y, index), so that equal points are adjacent and the
  // first of them has the lowest index; keep only that one.
  o.p.reserve(n);
  o.id.reserve(n);
  o.key.reserve(n);
  auto by_xy = [&](const Triangle& r, const Triangle& s) {
    const Point &p = pts[r[1]], &q = pts[s[1]];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return r[1] < s[1];
  };
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && a[j][0] == a[i][0]) ++j;
    if (j - i > 1) std::sort(a + i, a + j, by_xy);
    for (std::size_t k = i; k < j; ++k) {
      const Point& q = pts[a[k][1]];
      if (k > i && q == o.p.back()) continue;
      o.p.push_back(q);
      o.id.push_back(a[k][1]);
      o.key.push_back(a[k][0]);
    }
    i = j;
  }
  scratch.clear();  // the capacity (2n triangles, more than 2n - 5) stays for the output
  return o;
}

template <class K>
class Triangulator {
 public:
  explicit Triangulator(Ordered& o) : o_(o) {
    // At most 3n - 6 live edges; deletions recycle quads, so the peak stays close to that.
    edges_.reserve(3 * o.p.size() + 16);
  }

  Hull run() {
    return part(0, static_cast<uint32_t>(o_.p.size()), 2 * o_.bits - 1, Frame::vertical, 0);
  }
  QuadEdges& edges() { return edges_; }

 private:
  using Q = QuadEdges;

  const Point& pt(uint32_t v) const { return o_.p[v]; }
  int orient(uint32_t a, uint32_t b, uint32_t c) const {
    return K::orient2d(pt(a), pt(b), pt(c));
  }
  int incircle(uint32_t a, uint32_t b, uint32_t c, uint32_t d) const {
    return K::incircle(pt(a), pt(b), pt(c), pt(d));
  }
  bool rightof(uint32_t v, Edge e) const { return orient(v, edges_.dest(e), edges_.org(e)) > 0; }
  bool leftof(uint32_t v, Edge e) const { return orient(v, edges_.org(e), edges_.dest(e)) > 0; }
  bool before(Frame f, uint32_t a, uint32_t b) const { return precedes(f, pt(a), pt(b)); }

  void move(uint32_t from, uint32_t to) {  // element `from` to position `to`, order kept
    auto shift = [&](auto& v) {
      if (from < to) std::rotate(v.begin() + from, v.begin() + from + 1, v.begin() + to + 1);
      else std::rotate(v.begin() + to, v.begin() + from, v.begin() + from + 1);
    };
    shift(o_.p);
    shift(o_.id);
    shift(o_.key);
  }

  // Triangulates positions lo..hi-1 (at least 2), whose keys agree above bit `bit` and are
  // sorted, and returns the hull in the frame `frame` of the caller's cut. `zoom` counts the
  // nested bounding boxes the keys come from (see one_cell).
  Hull part(uint32_t lo, uint32_t hi, int bit, Frame frame, int zoom) {
    for (;;) {
      const uint32_t n = hi - lo;
      if (n <= 3) return base(lo, hi, frame);
      if (bit < 0) return one_cell(lo, hi, frame, zoom);
      const uint32_t mask = 1u << bit;
      const uint32_t s = static_cast<uint32_t>(
          std::partition_point(o_.key.begin() + lo, o_.key.begin() + hi,
                               [mask](uint32_t k) { return (k & mask) == 0; }) -
          o_.key.begin());
      if (s == lo || s == hi) {  // every point on one side of this cut: the next bit
        --bit;
        continue;
      }
      const Frame f = (bit & 1) ? Frame::vertical : Frame::horizontal;
      uint32_t cut = s;
      // A part of one point has no hull edge to merge: give it the nearest point of the other
      // side in f (the other side's first point in f, or the last), which keeps the cut a
      // lexicographic one and the other side's keys sorted.
      if (s - lo == 1) {
        uint32_t m = s;
        for (uint32_t i = s + 1; i < hi; ++i)
          if (before(f, i, m)) m = i;
        move(m, s);
        cut = s + 1;
      } else if (hi - s == 1) {
        uint32_t m = lo;
        for (uint32_t i = lo + 1; i < s; ++i)
          if (before(f, m, i)) m = i;
        move(m, s - 1);
        cut = s - 1;
      }
      const Hull l = part(lo, cut, bit - 1, f, zoom);
      const Hull r = part(cut, hi, bit - 1, f, zoom);
      const Hull h = merge(l, r, n);
      return f == frame ? h : reframe(h, frame, n);
    }
  }

  // Points that share one finest cell: a tight cluster, or magnitudes so spread that most points
  // fall in the cell of the smallest. A large group gets the cells of its own bounding box (one
  // zoom further) and goes on being cut in both directions; a small group, one whose points the
  // new cells cannot tell apart, or one kMaxZoom zooms deep is sorted in the frame and halved by
  // position, as in the original vertical-cut algorithm. The bound caps the recursion at about
  // kMaxZoom · 32 nested cuts (2·16 bits a zoom), a few hundred kilobytes of stack.
  // (Cells by the ranks of the coordinates in the group, which split any distribution evenly,
  // measured worse: 72 predicate calls a point against 47 on "mixed-magnitudes", whose points
  // hug the axes at every scale and are better cut geometrically.)
  static constexpr uint32_t kZoomMin = 32;
  static constexpr int kMaxZoom = 64;
  Hull one_cell(uint32_t lo, uint32_t hi, Frame f, int zoom) {
    const uint32_t m = hi - lo;
    std::vector<std::pair<uint32_t, uint32_t>> order(m);  // {sort key, position}
    if (m >= kZoomMin && zoom < kMaxZoom) {
      const Cells cells(o_.p.begin() + lo, o_.p.begin() + hi, m);
      bool split = false;
      for (uint32_t i = 0; i < m; ++i) {
        order[i] = {cells.key(o_.p[lo + i]), lo + i};
        split |= order[i].first != order[0].first;
      }
      if (split) {
        std::sort(order.begin(), order.end());
        permute(lo, order);
        return part(lo, hi, 2 * cells.bits() - 1, f, zoom + 1);
      }
    }
    for (uint32_t i = 0; i < m; ++i) order[i] = {0, lo + i};
    std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
      return before(f, a.second, b.second);
    });
    permute(lo, order);
    return halves(lo, hi, f);
  }

  // Positions lo.. become the points at order[i].second, with keys order[i].first.
  void permute(uint32_t lo, const std::vector<std::pair<uint32_t, uint32_t>>& order) {
    std::vector<Point> p(order.size());
    std::vector<uint32_t> id(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      p[i] = o_.p[order[i].second];
      id[i] = o_.id[order[i].second];
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
      o_.p[lo + i] = p[i];
      o_.id[lo + i] = id[i];
      o_.key[lo + i] = order[i].first;
    }
  }

  // Positions lo..hi-1 sorted in f: halved by position.
  Hull halves(uint32_t lo, uint32_t hi, Frame f) {
    const uint32_t n = hi - lo;
    if (n <= 3) return base(lo, hi, f);
    const uint32_t mid = lo + n / 2;
    const Hull l = halves(lo, mid, f);
    const Hull r = halves(mid, hi, f);
    return merge(l, r, n);
  }

  // Two or three points, in any order in the array; ordered here in f.
  Hull base(uint32_t lo, uint32_t hi, Frame f) {
    uint32_t s1 = lo, s2 = lo + 1;
    if (before(f, s2, s1)) std::swap(s1, s2);
    if (hi - lo == 2) {
      const Edge a = edges_.make_edge(s1, s2);
      return {a, Q::sym(a)};
    }
    uint32_t s3 = lo + 2;
    if (before(f, s3, s2)) {
      std::swap(s2, s3);
      if (before(f, s2, s1)) std::swap(s1, s2);
    }
    const Edge a = edges_.make_edge(s1, s2);
    const Edge b = edges_.make_edge(s2, s3);
    edges_.splice(Q::sym(a), b);
    const int o = orient(s1, s2, s3);
    if (o > 0) {
      edges_.connect(b, a);
      return {a, Q::sym(b)};
    }
    if (o < 0) {
      const Edge c = edges_.connect(b, a);
      return {Q::sym(c), c};
    }
    return {a, Q::sym(b)};  // collinear: the chain s1 - s2 - s3
  }

  // The hull handles of h for the frame f: the first and last points in f, found by walking the
  // outer boundary. Along the boundary of a convex polygon (or there and back along a chain) a
  // lexicographic order is unimodal, so walking while the neighbour comes earlier (later) ends
  // at the first (last) point.
  Hull reframe(Hull h, Frame f, std::size_t m) {
    Budget walk("hull walk", m);
    Edge e = h.left;  // outer face on its right; the hull continues at dest(e)
    if (before(f, edges_.dest(e), edges_.org(e))) {
      do {
        walk.step();
        e = edges_.rprev(e);
      } while (before(f, edges_.dest(e), edges_.org(e)));
    } else {
      for (;;) {  // backwards: the previous hull edge is sym(oprev(e))
        const Edge p = edges_.oprev(e);
        if (!before(f, edges_.dest(p), edges_.org(e))) break;
        walk.step();
        e = Q::sym(p);
      }
    }
    Edge x = edges_.onext(h.right);  // outer face on its right, leaving the old last point
    if (before(f, edges_.org(x), edges_.dest(x))) {
      do {
        walk.step();
        x = edges_.rprev(x);
      } while (before(f, edges_.org(x), edges_.dest(x)));
    } else {
      for (;;) {
        const Edge p = edges_.oprev(x);
        if (!before(f, edges_.org(x), edges_.dest(p))) break;
        walk.step();
        x = Q::sym(p);
      }
    }
    return {e, edges_.oprev(x)};
  }

  // The rising bubble. Every point of l precedes every point of r in the frame of the cut.
  Hull merge(Hull l, Hull r, std::size_t m) {
    Edge ldo = l.left, ldi = l.right, rdi = r.left, rdo = r.right;
    // Lower common tangent: walk ldi clockwise and rdi counter-clockwise along their hulls
    // until no point of either hull lies below the line through their origins.
    Budget tangent("lower-tangent walk", m);
    for (;;) {
      tangent.step();
      if (leftof(edges_.org(rdi), ldi)) {
        ldi = edges_.lnext(ldi);
      } else if (rightof(edges_.org(ldi), rdi)) {
        rdi = edges_.rprev(rdi);
      } else {
        break;
      }
    }
    // basel runs from right to left; the unfinished region lies on its right (above it).
    Edge basel = edges_.connect(Q::sym(rdi), ldi);
    if (edges_.org(ldi) == edges_.org(ldo)) ldo = Q::sym(basel);
    if (edges_.org(rdi) == edges_.org(rdo)) rdo = basel;

    Budget rise("rising bubble", m), del("candidate deletion", m);
    for (;;) {
      rise.step();
      const uint32_t bo = edges_.org(basel), bd = edges_.dest(basel);
      // Left candidate: the first edge counter-clockwise from basel at its left end. While the
      // next one's destination is strictly inside the circle through basel and the candidate,
      // the candidate is not Delaunay in the union and goes.
      Edge lcand = edges_.onext(Q::sym(basel));
      bool lvalid = orient(edges_.dest(lcand), bd, bo) > 0;
      if (lvalid) {
        bool deleted = false;
        for (;;) {
          const Edge t = edges_.onext(lcand);
          // Wrapping round to basel: incircle with a repeated point is 0, nothing to test.
          if (t == Q::sym(basel) || incircle(bd, bo, edges_.dest(lcand), edges_.dest(t)) <= 0)
            break;
          del.step();
          edges_.remove(lcand);
          lcand = t;
          deleted = true;
        }
        if (deleted) lvalid = orient(edges_.dest(lcand), bd, bo) > 0;
      }
      // Right candidate: the mirror image, clockwise from basel at its right end.
      Edge rcand = edges_.oprev(basel);
      bool rvalid = orient(edges_.dest(rcand), bd, bo) > 0;
      if (rvalid) {
        bool deleted = false;
        for (;;) {
          const Edge t = edges_.oprev(rcand);
          if (t == basel || incircle(bd, bo, edges_.dest(rcand), edges_.dest(t)) <= 0) break;
          del.step();
          edges_.remove(rcand);
          rcand = t;
          deleted = true;
        }
        if (deleted) rvalid = orient(edges_.dest(rcand), bd, bo) > 0;
      }
      if (!lvalid && !rvalid) break;  // basel is the upper common tangent
      // Both valid: the right candidate wins only when strictly inside the left one's circle.
      if (!lvalid || (rvalid && incircle(edges_.dest(lcand), edges_.org(lcand),
                                         edges_.org(rcand), edges_.dest(rcand)) > 0)) {
        basel = edges_.connect(rcand, Q::sym(basel));
      } else {
        basel = edges_.connect(Q::sym(basel), Q::sym(lcand));
      }
    }
    return {ldo, rdo};
  }

  Ordered& o_;
  QuadEdges edges_;
};

// Every face but the outer one is a triangle (exact arithmetic; with a kernel that contradicts
// itself the faces may be anything, and the output is then as wrong as the kernel, but always
// made of input indices). The records of the outer face, left of sym(hull.left), are marked so
// that the scan skips them. A triangle is reported from the record that leaves its smallest
// vertex (vertices are positions, distinct), which needs that record's quad and its lnext's
// only: one access off the sequential scan per quad.
inline void extract_triangles(QuadEdges& qe, Hull hull, const Ordered& o,
                              std::vector<Triangle>& out) {
  using Q = QuadEdges;
  qe.mark_free_quads();
  const Edge first = Q::sym(hull.left);
  Edge e = first;
  Budget walk("outer-face walk", o.p.size());
  do {
    walk.step();
    qe.mark(e);
    e = qe.lnext(e);
  } while (e != first);
  out.reserve(2 * o.p.size());
  const std::size_t n = o.p.size();
  for (uint32_t q = 0; q < qe.quads(); ++q) {
    const uint32_t u = qe.raw_org(4 * q), v = qe.raw_org(4 * q + 2);
    if (u == Q::kFree) continue;
    // The left face of 4q leaves u first when u < v; that of 4q+2 leaves v first when v < u.
    // The other record leaves max(u, v), never the smallest vertex: one report per quad at most.
    const uint32_t pu = u & ~Q::kMarked, pv = v & ~Q::kMarked;
    if ((pu < pv ? u : v) & Q::kMarked) continue;
    const Edge r = pu < pv ? 4 * q : 4 * q + 2;
    const uint32_t a = std::min(pu, pv), b = std::max(pu, pv);
    const uint32_t c = qe.raw_org(Q::sym(qe.lnext(r))) & ~Q::kMarked;
    if (a < c && c < n) out.push_back({o.id[a], o.id[b], o.id[c]});
  }
}

template <class K>
Mesh run(const Input& input) {
  Mesh mesh;
  mesh.vertices = input.points;
  // 3n quads of 4 records must be nameable in 32 bits, and positions must leave the top bit of
  // an origin free for the final scan's marks.
  if (input.points.size() >= std::size_t{1} << 28)
    throw std::runtime_error("dnc: more than 2^28 points do not fit its 32-bit edge records");
  Ordered o = order_points(input.points, mesh.triangles);
  if (o.p.size() < 3) {
    mesh.triangles = {};
    return mesh;
  }
  if (2 * o.p.size() < input.points.size()) mesh.triangles = {};  // mostly duplicates
  Triangulator<K> tri(o);
  const Hull hull = tri.run();
  extract_triangles(tri.edges(), hull, o, mesh.triangles);
  return mesh;
}

}  // namespace circumspect::impl::dnc_detail
