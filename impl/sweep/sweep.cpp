// `sweep`: the radial sweep-hull (Sinclair's s-hull, in the form Delaunator made popular), with
// Lawson legalisation by exact incircle after every insertion.
//
// Which sweep and why. A seed triangle is grown one point at a time, in order of distance from
// its circumcentre; each new point is joined to the hull edges it sees and the new triangles are
// legalised by flips. We chose it over the sweep-line methods because every decision it makes is
// an orient2d or incircle sign on input points:
//   - Fortune's sweep orders its events by the tops of circumcircles, i.e. by constructed
//     (rounded) coordinates; an exact event queue and beach line need predicates our kernels do
//     not have.
//   - Domiter–Žalik's sweep-line keeps an x-monotone advancing front plus basin and angle
//     heuristics, which are easy to get wrong on collinear input and give a long, ragged front.
// The radial order keeps the hull small and round, so a hash of hull vertices by pseudo-angle
// usually finds a visible edge at once, and the data structure is just half-edge arrays plus a
// doubly linked hull.
//
// What is heuristic and what is exact. The seed choice, the insertion order and the hash are
// floating-point heuristics: they only affect speed. Ordered by EXACT distance from any centre c,
// every point would lie outside the closed hull of the points before it (a point at distance
// >= r from c lies in the hull of points of the closed disc of radius r only if it is one of
// them), but our distances are rounded, c is rounded and other points may lie inside the seed
// circle, so nothing rests on the order. Correctness rests on exact signs alone:
//   - the seed triangle is checked with orient2d (collinear candidates are rejected);
//   - an edge is visible from p only when orient2d says p is strictly to its right;
//   - when the hull search near p's hash bucket finds no visible edge, a visibility walk through
//     the triangles decides: p lies in a triangle, on an interior edge or on a hull edge (and is
//     inserted there), or it leaves through a hull edge that it sees;
//   - an edge is flipped only when incircle is strictly positive (cocircular edges are kept).
// Points collinear with a hull edge and beyond it leave that edge unseen (orient2d = 0), so the
// edge's end stays a hull vertex with a straight angle: collinear hull points are vertices and
// the hull is a convex polygon whose consecutive edges may be collinear.
//
// Data structure (Delaunator's): triangle t has corners tris[t][0..2], counter-clockwise; half-
// edge h = 3t + i runs from corner i of t to corner i + 1 (mod 3), with t on its left; twin[h]
// is the opposite half-edge, or NONE on the hull. The hull is a counter-clockwise cycle
// hull_next/hull_prev over vertices; hull_tri[v] is the half-edge v → hull_next[v]. Vertices are
// numbered by insertion rank (points copied in that order, for locality) and mapped back at the
// end. Duplicates are dropped before the sweep (equal points are adjacent in the sorted order,
// first copy first), so the sweep never meets a point equal to a vertex.

#include "impl/sweep/sweep.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "predicates/kernel.h"

namespace circumspect::impl {
namespace {

constexpr uint32_t NONE = std::numeric_limits<uint32_t>::max();

inline uint32_t next_he(uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
inline uint32_t prev_he(uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }

[[noreturn]] void budget_exhausted(const char* loop, std::size_t budget, uint32_t rank,
                                   uint32_t input_index) {
  throw std::runtime_error("sweep: " + std::string(loop) + " exceeded its step budget of " +
                           std::to_string(budget) + " while inserting point #" +
                           std::to_string(rank) + " of the sweep (input index " +
                           std::to_string(input_index) + ")");
}

[[noreturn]] void inconsistent(const char* what, uint32_t rank, uint32_t input_index) {
  throw std::runtime_error("sweep: " + std::string(what) + " while inserting point #" +
                           std::to_string(rank) + " of the sweep (input index " +
                           std::to_string(input_index) + "); the kernel's signs are inconsistent");
}

// ---------------------------------------------------------------------------------------------
// Heuristics (floating point; they choose an order, never a topology).

// 2^k as two exact double factors, for k in [-2096, 2046], where 2^k itself may not be a double.
struct Pow2 {
  double a, b;
};
inline Pow2 pow2(int k) { return {std::ldexp(1.0, k / 2), std::ldexp(1.0, k - k / 2)}; }
inline double times(double x, Pow2 f) { return x * f.a * f.b; }

// Scaling by a power of two (and a translation when the set sits far from the origin) under
// which differences of coordinates cannot overflow. Translation is skipped when the origin is
// within a few extents of the box: then the scaling is exact, and points clustered near zero at
// many magnitudes keep their relative positions.
struct Frame {
  double tx = 0, ty = 0;
  Pow2 f{1, 1};
  Point operator()(const Point& p) const { return {times(p.x - tx, f), times(p.y - ty, f)}; }
};

// Also rejects a non-finite coordinate (a precondition of the kernels, which the readers in
// core/ enforce; checked here too, because NaN would break the sort below).
Frame heuristic_frame(const std::vector<Point>& pts) {
  double minx = pts[0].x, maxx = pts[0].x, miny = pts[0].y, maxy = pts[0].y;
  bool finite = true;
  for (const Point& p : pts) {
    minx = std::min(minx, p.x), maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
    finite = finite && std::isfinite(p.x) && std::isfinite(p.y);
  }
  if (!finite)
    throw std::runtime_error("sweep: the input has a coordinate that is not a finite number");
  // Halves first: no overflow near the largest doubles.
  const double cx = 0.5 * minx + 0.5 * maxx, cy = 0.5 * miny + 0.5 * maxy;
  const double ext = std::max(0.5 * maxx - 0.5 * minx, 0.5 * maxy - 0.5 * miny);
  Frame frame;
  double size;
  if (std::abs(cx) <= 4 * ext && std::abs(cy) <= 4 * ext) {
    size = std::max({std::abs(minx), std::abs(maxx), std::abs(miny), std::abs(maxy)});
  } else {
    frame.tx = cx, frame.ty = cy, size = ext;  // |p - t| <= ext (same signs), so no overflow
  }
  int e = 0;
  if (size > 0) std::frexp(size, &e);  // e in [-1073, 1024]
  frame.f = pow2(-e);
  return frame;
}

// The seed's frame: the heuristic frame, then origin at the first seed and unit about the
// seed's first edge, so that circle arithmetic and distance codes keep their precision at any
// magnitude. `centre` (in this frame) is the centre of the radial order.
struct SeedFrame {
  Frame global;
  Point origin;
  Pow2 f{1, 1};
  Point centre;
  Point operator()(const Point& p) const {
    const Point q = global(p);
    return {times(q.x - origin.x, f), times(q.y - origin.y, f)};
  }
};

// A sortable code of dx² + dy² for any finite doubles, monotone in the value (up to the two
// mantissa bits it drops) and computed without overflow or underflow: a double's exponent field
// widened to 13 bits, so squares of 2^-1074 and of 2^1024 both have distinct codes. Non-finite
// input sorts last.
inline uint64_t distance_code(double dx, double dy) {
  constexpr int64_t offset = 1200;  // keeps the widened exponent field in [1, 8191]
  const double m = std::max(std::abs(dx), std::abs(dy));
  if (!(m <= std::numeric_limits<double>::max())) return std::numeric_limits<uint64_t>::max();
  if (m == 0) return 0;
  int e = 0;
  if (!(m >= 0x1p-480 && m <= 0x1p480)) {
    std::frexp(m, &e);
    dx = std::ldexp(dx, -e), dy = std::ldexp(dy, -e);
  }
  const double v = dx * dx + dy * dy;  // = (dx² + dy²)·2^-2e, a normal double
  return (std::bit_cast<uint64_t>(v) >> 2) + (uint64_t(2 * int64_t(e) + offset) << 50);
}

// q is much nearer p than s is: by a factor of 256 in distance (2^16 in the code's square).
inline bool much_nearer(const Point& p, const Point& q, const Point& s) {
  constexpr uint64_t factor = uint64_t(16) << 50;
  const uint64_t near = distance_code(p.x - q.x, p.y - q.y),
                 far = distance_code(p.x - s.x, p.y - s.y);
  return far > factor && near < far - factor;
}

// The coordinate-wise median of an evenly spaced sample: where the points are dense (for sets
// spread over many magnitudes it is near their densest cluster, unlike the box centre).
Point sample_median(const std::vector<Point>& pts, const Frame& frame) {
  const std::size_t count = std::min<std::size_t>(pts.size(), 1023);
  std::vector<double> xs(count), ys(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Point q = frame(pts[k * pts.size() / count]);
    xs[k] = q.x, ys[k] = q.y;
  }
  std::nth_element(xs.begin(), xs.begin() + count / 2, xs.end());
  std::nth_element(ys.begin(), ys.begin() + count / 2, ys.end());
  return {xs[count / 2], ys[count / 2]};
}

// Delaunator's pseudo-angle in [0, 1), monotone in the true angle of (dx, dy).
inline double pseudo_angle(double dx, double dy) {
  const double d = std::abs(dx) + std::abs(dy);
  if (!(d > 0) || !std::isfinite(d)) return 0;
  const double p = dx / d;
  return (dy > 0 ? 3 - p : 1 + p) / 4;
}

// The hull hash: buckets of pseudo-angle around the centre of the radial order.
struct AngleHash {
  SeedFrame frame;
  uint32_t size = 1;
  uint32_t operator()(const Point& p) const {
    const Point q = frame(p);
    const auto k = uint32_t(pseudo_angle(q.x - frame.centre.x, q.y - frame.centre.y) * size);
    return k >= size ? size - 1 : k;
  }
};

// Circumradius² and circumcentre of (0, 0), b, c (the seed's own frame).
inline double circumradius2(const Point& b, const Point& c) {
  const double bl = b.x * b.x + b.y * b.y, cl = c.x * c.x + c.y * c.y;
  const double d = 0.5 / (b.x * c.y - b.y * c.x);
  const double x = (c.y * bl - b.y * cl) * d, y = (b.x * cl - c.x * bl) * d;
  return x * x + y * y;  // inf or NaN for (numerically) collinear triples: never chosen
}
inline Point circumcentre(const Point& b, const Point& c) {
  const double bl = b.x * b.x + b.y * b.y, cl = c.x * c.x + c.y * c.y;
  const double d = 0.5 / (b.x * c.y - b.y * c.x);
  return {(c.y * bl - b.y * cl) * d, (b.x * cl - c.x * bl) * d};
}

// ---------------------------------------------------------------------------------------------

template <class K>
class Sweep {
 public:
  // P: distinct points in insertion order, P[0..2] the seed triangle counter-clockwise.
  // orig: input index of each.
  Sweep(std::vector<Point> P, std::vector<uint32_t> orig, const AngleHash& hash_key)
      : P_(std::move(P)), orig_(std::move(orig)), hash_key_(hash_key), hash_(hash_key.size, NONE) {
    const std::size_t m = P_.size();
    tris_.reserve(2 * m);  // at most 2m - 5 triangles
    twin_.reserve(6 * m);
    hull_next_.resize(m);
    hull_prev_.resize(m);
    hull_tri_.assign(m, NONE);
    // hull_next[v] == v marks "not on the hull" (a live hull has at least three vertices).
    for (uint32_t v = 0; v < m; ++v) hull_next_[v] = hull_prev_[v] = v;

    add_triangle(0, 1, 2);
    for (uint32_t h = 0; h < 3; ++h) attach(h, NONE);
    for (uint32_t v = 0; v < 3; ++v) {
      hull_next_[v] = (v + 1) % 3;
      hull_prev_[v] = (v + 2) % 3;
      hash_[hash_key_(P_[v])] = v;
    }
    hull_size_ = 3;
    last_hull_ = 2;
  }

  void run() {
    for (uint32_t r = 3; r < P_.size(); ++r) insert(r);
  }

  // The triangles in input indices (the sweep is spent: its storage is handed over).
  std::vector<Triangle> take_triangles() {
    for (Triangle& t : tris_)
      for (uint32_t& v : t) v = orig_[v];
    return std::move(tris_);
  }

 private:
  std::vector<Point> P_;
  std::vector<uint32_t> orig_;
  AngleHash hash_key_;
  std::vector<uint32_t> hash_;  // bucket → some vertex that was on the hull (check before use)
  std::vector<Triangle> tris_;  // corners in rank numbering, counter-clockwise
  std::vector<uint32_t> twin_;  // per half-edge 3t + i: the opposite half-edge, or NONE
  std::vector<uint32_t> hull_next_, hull_prev_, hull_tri_;
  std::vector<uint32_t> stack_;  // half-edges opposite the new point, still to be legalised
  uint32_t hull_size_ = 0;
  uint32_t last_hull_ = 0;  // a vertex surely on the hull: the last one added to it
  uint32_t recent_ = 0;     // a triangle incident to the last point inserted (rank r - 1)

  // Half-edge h is corner h % 3 of triangle h / 3, running to the next corner.
  uint32_t& corner(uint32_t h) { return tris_[h / 3][h % 3]; }
  uint32_t corner(uint32_t h) const { return tris_[h / 3][h % 3]; }

  uint32_t add_triangle(uint32_t a, uint32_t b, uint32_t c) {
    const auto t = uint32_t(tris_.size());
    tris_.push_back({a, b, c});
    twin_.insert(twin_.end(), {NONE, NONE, NONE});
    return t;
  }
  void set_triangle(uint32_t t, uint32_t a, uint32_t b, uint32_t c) { tris_[t] = {a, b, c}; }
  void link(uint32_t a, uint32_t b) { twin_[a] = b, twin_[b] = a; }
  // Gives half-edge h the twin `other`; NONE makes h a hull edge, which keeps the invariant
  // hull_tri[origin] = h. Used for every half-edge whose slot changes.
  void attach(uint32_t h, uint32_t other) {
    twin_[h] = other;
    if (other != NONE)
      twin_[other] = h;
    else
      hull_tri_[corner(h)] = h;
  }

  // Edge v → hull_next[v] is visible from p: p strictly to its right (outside).
  bool visible(uint32_t v, const Point& p) const {
    return K::orient2d(P_[v], P_[hull_next_[v]], p) < 0;
  }

  // How far the hull search goes before it hands over to the point-location walk, which is
  // not slowed down by long hulls (collinear sides, convex position) or by points that the
  // rounded order put inside the hull.
  static constexpr uint32_t kHullSearch = 16;

  void insert(uint32_t r) {
    const Point& p = P_[r];
    // A hull vertex from p's bucket or the nearest one before it (smaller pseudo-angle), so that
    // the forward search below usually starts just before p's visible edges.
    const auto hs = uint32_t(hash_.size());
    uint32_t start = last_hull_;
    for (uint32_t j = 0, k = hash_key_(p); j < hs; ++j, k = (k == 0 ? hs - 1 : k - 1)) {
      const uint32_t s = hash_[k];
      if (s != NONE && hull_next_[s] != s) {
        start = s;
        break;
      }
    }
    start = hull_prev_[start];

    // When the last point inserted is much nearer p than the hull vertex is (runs of points
    // that the order put together: clusters, ties), walk from it at once. Otherwise search the
    // hull a few edges forward from start, then a few backward (visible edges are contiguous),
    // and walk from the hull only if that fails. Both are heuristics; any walk start is correct.
    // The walk either ends in the triangle, edge or hull edge holding p (p lies in the closed
    // hull) or leaves through a hull edge that p sees.
    uint32_t from = recent_;
    if (!much_nearer(p, P_[r - 1], P_[start])) {
      const uint32_t reach = std::min(kHullSearch, hull_size_);
      uint32_t e = start;
      for (uint32_t steps = 0; steps < reach; ++steps, e = hull_next_[e])
        if (visible(e, p)) return insert_outside(r, e, e == start);
      e = start;
      for (uint32_t steps = 0; steps < reach; ++steps)
        if (e = hull_prev_[e]; visible(e, p)) return insert_outside(r, e, true);
      from = hull_tri_[start] / 3;
    }
    const Located at = locate(r, from);
    if (at.outside) return insert_outside(r, corner(at.edge), true);
    if (at.edge == NONE)
      split_triangle(at.triangle, r);
    else if (twin_[at.edge] == NONE)
      split_hull_edge(at.edge, r);
    else
      split_edge(at.edge, r);
    legalize(r);
  }

  // p sees hull edge e → hull_next[e]. The visible edges are contiguous (the hull is convex):
  // with `look_back`, edges before e may be visible too; otherwise the edge before e is known
  // unseen. Each visible edge a → b gets the triangle (b, a, r); the chain's inner vertices
  // leave the hull and r joins it.
  void insert_outside(uint32_t r, uint32_t e, bool look_back) {
    const Point& p = P_[r];
    uint32_t first = e;
    if (look_back) {
      for (uint32_t steps = 0; visible(hull_prev_[first], p);) {
        first = hull_prev_[first];
        if (first == e || ++steps > hull_size_)
          budget_exhausted("the backward walk along visible hull edges", hull_size_, r, orig_[r]);
      }
    }
    // Edges from `first` up to e are known visible; beyond e each is tested.
    uint32_t a = first, prev_fan = NONE, k = 0;
    bool past_e = false;
    for (;;) {
      const uint32_t b = hull_next_[a];
      if (b == first) inconsistent("every hull edge is visible", r, orig_[r]);
      const uint32_t t = add_triangle(b, a, r);
      if (prev_fan == NONE) recent_ = t;
      attach(3 * t, hull_tri_[a]);
      if (prev_fan == NONE)
        attach(3 * t + 1, NONE);  // first → r is a hull edge of the new hull
      else
        link(3 * t + 1, prev_fan);
      prev_fan = 3 * t + 2;
      stack_.push_back(3 * t);
      if (a != first) hull_next_[a] = a;  // an inner vertex of the chain leaves the hull
      if (a == e) past_e = true;
      a = b;
      if (++k >= hull_size_)
        budget_exhausted("the fan over visible hull edges", hull_size_, r, orig_[r]);
      if (past_e && !visible(a, p)) break;
    }
    const uint32_t last = a;
    attach(prev_fan, NONE);  // r → last
    hull_next_[first] = r, hull_prev_[r] = first;
    hull_next_[r] = last, hull_prev_[last] = r;
    hull_size_ = hull_size_ + 2 - k;
    hash_[hash_key_(P_[r])] = r;
    hash_[hash_key_(P_[first])] = first;
    last_hull_ = r;
    legalize(r);
  }

  struct Located {
    uint32_t triangle = NONE;  // the triangle whose closure holds p
    uint32_t edge = NONE;      // the half-edge p lies on (interior of), or NONE
    bool outside = false;      // instead: p is outside the hull, strictly right of hull edge `edge`
  };

  // Visibility walk from triangle t toward p: cross an edge that has p strictly on its right.
  // In a Delaunay triangulation this visits no triangle twice, for any p (Edelsbrunner's
  // acyclicity of the in-front relation; our triangulation is Delaunay between insertions, and
  // a refinement of the Delaunay subdivision in the cocircular cases, which keeps it regular).
  Located locate(uint32_t r, uint32_t t) const {
    const Point& p = P_[r];
    uint32_t came = NONE;
    const std::size_t budget = tris_.size() + 2;
    for (std::size_t steps = 0;; ++steps) {
      if (steps > budget) budget_exhausted("the point-location walk", budget, r, orig_[r]);
      const uint32_t base = 3 * t;
      const uint32_t rot = came == NONE ? 0 : (came - base + 1) % 3;
      int zeros = 0;
      uint32_t exit = NONE, on_edge = NONE;
      for (uint32_t i = 0; i < 3; ++i) {
        const uint32_t h = base + (rot + i) % 3;
        if (h == came) continue;  // p is strictly left of it: we crossed it to get here
        const int o = K::orient2d(P_[corner(h)], P_[corner(next_he(h))], p);
        if (o < 0) {
          exit = h;
          break;
        }
        if (o == 0) ++zeros, on_edge = h;
      }
      if (exit != NONE) {
        came = twin_[exit];
        if (came == NONE) return {t, exit, true};
        t = came / 3;
        continue;
      }
      if (zeros >= 2)
        inconsistent("a point located on a vertex (duplicates were merged)", r, orig_[r]);
      return {t, on_edge, false};
    }
  }

  // r strictly inside triangle t = (v0, v1, v2): three triangles (v0,v1,r), (v1,v2,r), (v2,v0,r).
  void split_triangle(uint32_t t, uint32_t r) {
    const uint32_t v0 = corner(3 * t), v1 = corner(3 * t + 1), v2 = corner(3 * t + 2);
    const uint32_t o1 = twin_[3 * t + 1], o2 = twin_[3 * t + 2];
    set_triangle(t, v0, v1, r);
    recent_ = t;
    const uint32_t t1 = add_triangle(v1, v2, r), t2 = add_triangle(v2, v0, r);
    attach(3 * t1, o1);
    attach(3 * t2, o2);
    link(3 * t + 1, 3 * t1 + 2);
    link(3 * t1 + 1, 3 * t2 + 2);
    link(3 * t2 + 1, 3 * t + 2);
    stack_.insert(stack_.end(), {3 * t, 3 * t1, 3 * t2});
  }

  // r in the interior of edge h = va → vb, shared by (va, vb, vc) and (vb, va, vd).
  void split_edge(uint32_t h, uint32_t r) {
    const uint32_t g = twin_[h];
    const uint32_t va = corner(h), vb = corner(next_he(h)), vc = corner(prev_he(h)),
                   vd = corner(prev_he(g));
    const uint32_t o1 = twin_[next_he(h)], o2 = twin_[prev_he(h)];
    const uint32_t o3 = twin_[next_he(g)], o4 = twin_[prev_he(g)];
    const uint32_t A = h / 3, B = g / 3;
    set_triangle(A, vb, vc, r);
    set_triangle(B, vc, va, r);
    recent_ = A;
    const uint32_t C = add_triangle(va, vd, r), D = add_triangle(vd, vb, r);
    attach(3 * A, o1);
    attach(3 * B, o2);
    attach(3 * C, o3);
    attach(3 * D, o4);
    link(3 * A + 1, 3 * B + 2);
    link(3 * B + 1, 3 * C + 2);
    link(3 * C + 1, 3 * D + 2);
    link(3 * D + 1, 3 * A + 2);
    stack_.insert(stack_.end(), {3 * A, 3 * B, 3 * C, 3 * D});
  }

  // r in the interior of hull edge h = va → vb of (va, vb, vc): r becomes a hull vertex between
  // va and vb, with triangles (vb, vc, r) and (vc, va, r).
  void split_hull_edge(uint32_t h, uint32_t r) {
    const uint32_t va = corner(h), vb = corner(next_he(h)), vc = corner(prev_he(h));
    const uint32_t o1 = twin_[next_he(h)], o2 = twin_[prev_he(h)];
    const uint32_t A = h / 3;
    set_triangle(A, vb, vc, r);
    recent_ = A;
    const uint32_t B = add_triangle(vc, va, r);
    attach(3 * A, o1);
    attach(3 * B, o2);
    link(3 * A + 1, 3 * B + 2);
    attach(3 * A + 2, NONE);  // r → vb
    attach(3 * B + 1, NONE);  // va → r
    hull_next_[va] = r, hull_prev_[r] = va;
    hull_next_[r] = vb, hull_prev_[vb] = r;
    ++hull_size_;
    hash_[hash_key_(P_[r])] = r;
    last_hull_ = r;
    stack_.insert(stack_.end(), {3 * A, 3 * B});
  }

  // Lawson flips of the edges opposite r. Each flip adds an edge at r and none at r is ever
  // flipped away, so there are fewer flips than vertices: that bounds the loop.
  void legalize(uint32_t r) {
    const std::size_t budget = std::size_t(r) + 8;
    std::size_t flips = 0;
    while (!stack_.empty()) {
      const uint32_t a = stack_.back();
      stack_.pop_back();
      const uint32_t b = twin_[a];
      if (b == NONE) continue;
      // Triangle (p0 = r, pr, pl) on slots ar, a, al; across a, triangle (pl, pr, p1).
      const uint32_t ar = prev_he(a), al = next_he(a), bl = prev_he(b), br = next_he(b);
      const uint32_t p0 = corner(ar), pr = corner(a), pl = corner(al), p1 = corner(bl);
      if (K::incircle(P_[p0], P_[pr], P_[pl], P_[p1]) <= 0) continue;
      if (++flips > budget) budget_exhausted("legalisation (edge flips)", budget, r, orig_[r]);
      // A strictly positive incircle makes (p0, pr, p1, pl) strictly convex, so the new
      // triangles (p0, p1, pl) and (p0, pr, p1) are strictly counter-clockwise.
      const uint32_t hbl = twin_[bl], har = twin_[ar];
      corner(a) = p1;
      corner(b) = p0;
      attach(a, hbl);  // a: p1 → pl
      attach(b, har);  // b: p0 → pr
      link(ar, bl);    // the new diagonal p0 ↔ p1
      stack_.push_back(a);
      stack_.push_back(br);
    }
  }
};

template <class K>
Mesh run(const Input& input) {
  Mesh mesh;
  mesh.vertices = input.points;
  const std::vector<Point>& pts = input.points;
  const std::size_t n = pts.size();
  if (n < 3) return mesh;
  if (n > std::size_t(NONE) / 8)
    throw std::runtime_error("sweep: " + std::to_string(n) +
                             " points exceed the 32-bit half-edge index range");

  // Seeds: heuristic choice, exact acceptance. Strict < in input order keeps the first copy of
  // duplicated coordinates; the canonicalisation below makes sure of it anyway.
  SeedFrame local;
  local.global = heuristic_frame(pts);
  const Frame& global = local.global;
  const Point mid = sample_median(pts, global);
  uint32_t i0 = 0;
  uint64_t best = std::numeric_limits<uint64_t>::max();
  for (uint32_t i = 0; i < n; ++i) {
    const Point q = global(pts[i]);
    if (const uint64_t d = distance_code(q.x - mid.x, q.y - mid.y); d < best) best = d, i0 = i;
  }
  const Point s0 = global(pts[i0]);

  uint32_t i1 = NONE;
  best = std::numeric_limits<uint64_t>::max();
  for (uint32_t i = 0; i < n; ++i) {
    if (pts[i] == pts[i0]) continue;
    const Point q = global(pts[i]);
    const uint64_t d = distance_code(q.x - s0.x, q.y - s0.y);
    if (i1 == NONE || d < best) best = d, i1 = i;
  }
  if (i1 == NONE) return mesh;  // one distinct point

  const Point s1 = global(pts[i1]);
  int unit = 0;
  if (const double m = std::max(std::abs(s1.x - s0.x), std::abs(s1.y - s0.y)); m > 0)
    std::frexp(m, &unit);
  local.origin = s0;
  local.f = pow2(-unit);

  uint32_t i2 = NONE;
  {
    const Point b = local(pts[i1]);
    double smallest = std::numeric_limits<double>::infinity();
    for (uint32_t i = 0; i < n; ++i) {
      const double rr = circumradius2(b, local(pts[i]));
      if (rr < smallest && K::orient2d(pts[i0], pts[i1], pts[i]) != 0) smallest = rr, i2 = i;
    }
  }
  if (i2 == NONE) {  // no triple was numerically non-collinear: ask exactly, point by point
    for (uint32_t i = 0; i < n && i2 == NONE; ++i)
      if (K::orient2d(pts[i0], pts[i1], pts[i]) != 0) i2 = i;
  }
  if (i2 == NONE) return mesh;  // all collinear (exactly): no triangles

  // The first copy of each seed's coordinates.
  {
    uint32_t c0 = i0, c1 = i1, c2 = i2;
    for (uint32_t i = 0; i < n; ++i) {
      if (pts[i] == pts[i0] && i < c0) c0 = i;
      if (pts[i] == pts[i1] && i < c1) c1 = i;
      if (pts[i] == pts[i2] && i < c2) c2 = i;
    }
    i0 = c0, i1 = c1, i2 = c2;
  }
  if (K::orient2d(pts[i0], pts[i1], pts[i2]) < 0) std::swap(i1, i2);

  // Centre of the radial order: the seed circumcentre, or the centroid when that is useless.
  {
    const Point l0 = local(pts[i0]), l1 = local(pts[i1]), l2 = local(pts[i2]);
    Point c = circumcentre({l1.x - l0.x, l1.y - l0.y}, {l2.x - l0.x, l2.y - l0.y});
    c = {c.x + l0.x, c.y + l0.y};
    if (!(std::abs(c.x) <= 0x1p1000 && std::abs(c.y) <= 0x1p1000))
      c = {(l0.x + l1.x + l2.x) / 3, (l0.y + l1.y + l2.y) / 3};
    local.centre = c;
  }

  // Order by distance from the centre: one 64-bit word per point, the distance code's top bits
  // above the index. Ties of the shortened code are then ordered by coordinates and index, so
  // equal points are adjacent with their first copy first.
  const int shift = std::bit_width(uint64_t(n - 1));
  std::vector<uint64_t> order(n);
  for (uint32_t i = 0; i < n; ++i) {
    const Point q = local(pts[i]);
    order[i] = (distance_code(q.x - local.centre.x, q.y - local.centre.y) >> shift << shift) | i;
  }
  std::sort(order.begin(), order.end());
  const uint64_t index_mask = (uint64_t(1) << shift) - 1;
  auto by_coordinates = [&](uint64_t a, uint64_t b) {
    const Point &pa = pts[a & index_mask], &pb = pts[b & index_mask];
    if (pa.x != pb.x) return pa.x < pb.x;
    if (pa.y != pb.y) return pa.y < pb.y;
    return a < b;
  };
  for (std::size_t k = 0, end; k < n; k = end) {
    for (end = k + 1; end < n && order[end] >> shift == order[k] >> shift;) ++end;
    if (end - k > 1) std::sort(order.begin() + k, order.begin() + end, by_coordinates);
  }

  std::vector<Point> P;
  std::vector<uint32_t> orig;
  P.reserve(n), orig.reserve(n);
  for (uint32_t i : {i0, i1, i2}) P.push_back(pts[i]), orig.push_back(i);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = uint32_t(order[k] & index_mask);
    const Point& q = pts[i];
    if (k > 0 && q == pts[order[k - 1] & index_mask]) continue;  // a later copy
    if (q == P[0] || q == P[1] || q == P[2]) continue;           // a seed or a copy of one
    P.push_back(q), orig.push_back(i);
  }
  order = {};

  AngleHash hash_key;
  hash_key.frame = local;
  hash_key.size = uint32_t(std::max<double>(1, std::ceil(std::sqrt(double(P.size())))));
  Sweep<K> sweep(std::move(P), std::move(orig), hash_key);
  sweep.run();
  mesh.triangles = sweep.take_triangles();
  return mesh;
}

}  // namespace

Mesh sweep(const Input& input, const Options& options) {
  return predicates::with_kernel(options.kernel, [&](auto k) { return run<decltype(k)>(input); });
}

}  // namespace circumspect::impl
