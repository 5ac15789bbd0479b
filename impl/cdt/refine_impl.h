#pragma once
// refine: the algorithm (refine.h states the rules), templated on the kernel. A Refiner is the
// cdt Builder with a refinement phase between eating the holes and the output.
//
// State between steps, on top of the builder's invariants (I1)-(I3) (cdt_impl.h):
//   (R1) eaten_[t] says whether solid triangle t is outside the domain; every edge between a
//        kept triangle and an eaten one or a ghost is fixed (protect(): each hull edge that is no
//        input segment becomes a side of its own, owner kHullSide + k). Refinement only splits kept triangles and
//        fixed edges, and flips only unfixed edges, so a flip never joins the two regions and
//        every new triangle inherits the flag of the triangle it was cut from; two steps eat a
//        kept sliver and unfix the edge it shared with the outside, after fixing its other two
//        (a bend with no kept triangle beyond, bend(), before or during refinement, and
//        split_inward); an eaten triangle's entry in bad_ is dropped when popped;
//   (R2) the triangulation is the CDT of its vertices and fixed edges (I2 holds after every
//        insertion: each one is split + Lawson legalize_around, which never flips a fixed edge);
//   (R3) every kept triangle that was bad when last changed is in bad_, and every fixed edge of
//        a triangle that changed is in segments_: stale entries are dropped when popped (a bend
//        during refinement examines the triangles around its vertex and those its flips made).
// Ruppert's order: the encroached subsegments are all split before the next bad triangle is
// examined, so a circumcentre normally lands in the domain, visible from its triangle.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <queue>
#include <unordered_map>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "impl/cdt/cdt_impl.h"
#include "impl/cdt/refine.h"

namespace circumspect::impl::cdt_detail {

// Sides of the domain: an owner below the number of input segments is that segment; owners from
// kHullSide on are the protected hull edges, one each.
constexpr uint32_t kHullSide = uint32_t{1} << 31;

template <class K>
class Refiner : public Builder<K> {
  using B = Builder<K>;
  using B::eaten_;
  using B::input_;
  using B::last_;
  using B::options_;
  using B::owner_;
  using B::pts_;
  using B::rep_;
  using B::stack_;
  using B::tris_;
  using B::vtri_;

 public:
  Refiner(const Input& input, const Options& options, RefineStats& stats)
      : B(input, options, stats.cdt), rstats_(stats) {}

  Mesh run() {
    const double bound = options_.min_angle_deg;
    if (!(bound >= 0 && bound < 60))
      throw InputError("", 0,
                       "refine: the minimum angle must be at least 0 and below 60 degrees (got " +
                           B::shortest(bound) + ")");
    if (!(options_.max_area >= 0))
      throw InputError("", 0, "refine: the maximum area must not be negative");
    std::vector<uint32_t> order = this->distinct_in_insertion_order();
    rstats_.cdt.points = order.size();
    Mesh mesh;
    mesh.vertices = input_.points;
    if (!this->insert_points(order)) return mesh;
    this->insert_segments();
    this->eat();
    const auto t0 = std::chrono::steady_clock::now();
    bound_rad_ = bound * std::numbers::pi / 180;
    if (bound > 0) {
      const double c = std::cos(bound_rad_);
      offconstant_ = 0.475 * std::sqrt((1 + c) / (1 - c));
    }
    base_ = static_cast<uint32_t>(pts_.size());
    vseg_.assign(pts_.size(), kNone);
    protect();
    bend_through_ulp_apexes();
    find_apexes();
    refine();
    count_ulp_apexes();
    unprotect();
    report();
    rstats_.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    this->output(mesh);
    // The pieces of the hull edges that bound the domain are listed as segments too, as
    // Triangle's -c lists the hull: split and rounded, they are what the checks' tolerance
    // recognises as the hull (properties/constraints.cpp, listed edges within T of one).
    std::sort(hull_pieces_.begin(), hull_pieces_.end());
    mesh.segments.insert(mesh.segments.end(), hull_pieces_.begin(), hull_pieces_.end());
    return mesh;
  }

 private:
  // The order bad triangles are fixed in: those with a bad angle first, shortest edge first
  // (the smallest features first: their points settle the grading around them before larger
  // triangles nearby are split, which then need fewer points; on the 10^4-vertex star of
  // bench_refine this took 30° from 30,205 Steiner points to 21,563 and 33° from 90,946 to
  // 31,993, where smallest angle first had been the order), then area-only ones, largest first.
  struct Bad {
    bool area_only;
    double key;  // angle: log2 of the shortest edge; area only: max_area / area
    uint32_t t;
    std::array<uint32_t, 3> v;
    bool operator<(const Bad& o) const {  // a min-heap by (area_only, key)
      return area_only != o.area_only ? area_only : key > o.key;
    }
  };

  struct Shape {
    bool angle_bad = false, area_bad = false;
    int smallest = 0;  // the corner of the smallest angle
    double angle = 0;  // radians
    double area = 0;
    double shortest = 0;  // log2 of the length of the shortest edge (opposite `smallest`)
  };

  bool kept(uint32_t t) const { return !tris_[t].ghost() && !eaten_[t]; }

  uint32_t owner_of(uint32_t a, uint32_t b) const {
    const auto it = owner_.find(edge_key(a, b));
    return it == owner_.end() ? kNone : it->second;
  }

  void protect() {
    for (uint32_t t = 0; t < tris_.size(); ++t) {
      if (!kept(t)) continue;
      for (int i = 0; i < 3; ++i) {
        const uint32_t u = tris_[t].n[i];
        if (tris_[t].is_fixed(i) || kept(u)) continue;
        this->set_fixed(t, i, true);
        const uint32_t a = tris_[t].v[next3(i)], b = tris_[t].v[prev3(i)];
        owner_[edge_key(a, b)] = kHullSide + hull_sides_++;
        hull_ends_.push_back({pts_[a], pts_[b]});
      }
    }
  }

  // Before refinement: a vertex within the scale of rounding of a subsegment's line, inside its
  // diametral circle (a segment ending an ulp from another, or from the hull), on a kept side.
  // The sliver between them cannot be refined (every split would follow the vertex down to an
  // ulp), so the subsegment is bent through the vertex: the two edges of the sliver that meet
  // there become its pieces. With kept triangles on both sides the old edge is flipped away;
  // with none beyond (the hull, a hole, a sliver bent off before) the sliver leaves the domain,
  // a pocket within T of the boundary. bend() is one such bend, also used during refinement.
  // What is left at the vertex is the input's own angle, between its segments and the chain,
  // which the corner and rung rules see (find_apexes runs after this). The chain stays within
  // the checkers' tolerance T of its segment (at_rounding_scale is T's 2^-40), and the vertex is
  // on another segment, as the constraints checker requires of an input vertex off a chain's
  // segment. No vertex is made, and each (side, vertex) pair bends at most once, so this ends.
  void bend_through_ulp_apexes() {
    std::vector<std::pair<uint32_t, uint32_t>> todo;
    for (uint32_t t = 0; t < tris_.size(); ++t) {
      if (!kept(t)) continue;
      for (int i = 0; i < 3; ++i)
        if (tris_[t].is_fixed(i)) todo.push_back({tris_[t].v[next3(i)], tris_[t].v[prev3(i)]});
    }
    bend_all(todo);
  }

  // After a split at v: the subsegments opposite v that v now lies beside at the scale of
  // rounding (a piece of a bundle ulps from another piece that was split) bend through it, as
  // before refinement; encroached() passes such pieces over, and their neighbours could not be
  // split (pslg-nearly-parallel with --convex-hull: a 2.3-long piece beside a split chain).
  void bend_beside(uint32_t v) {
    std::vector<std::pair<uint32_t, uint32_t>> todo;
    this->rotate(v, [&](uint32_t t) {
      const Tri& X = tris_[t];
      const int k = X.index(v);
      if (kept(t) && X.is_fixed(k)) todo.push_back({X.v[next3(k)], X.v[prev3(k)]});
      return false;
    });
    bend_all(todo, 44);
  }

  // Whether any bent; `below` as bend's.
  bool bend_all(std::vector<std::pair<uint32_t, uint32_t>>& todo, int below = 40) {
    bool any = false;
    while (!todo.empty()) {
      const auto [a, b] = todo.back();
      todo.pop_back();
      const uint32_t w = bend(a, b, below);
      if (w == kNone) continue;
      any = true;
      todo.push_back({a, w});
      todo.push_back({b, w});
    }
    return any;
  }

  // One bend of the rule above: subsegment (a, b) through the apex w of a triangle beside it,
  // which becomes the vertex between its two new pieces; w, or kNone when no apex qualifies.
  // Also during refinement, for a subsegment with no valid split point (split_segment): in a
  // bundle of segments ulps apart a piece beside a sliver whose apex lies on another segment
  // of the bundle can only bend through it.
  // The vertex must lie within 2^-below of the coordinates of the piece's line: 2^-40, the
  // checkers' tolerance, where the piece could not be split otherwise; 2^-44 (some 256 ulps)
  // beside a new split point, where the piece could still be split: at 2^-40 there, on segments
  // 10^10 longer than their distance apart, a bend 3000 ulps wide turned the refinement into
  // 1.4·10^4 failed splits, each growing a cavity of exact tests (fuzz_refine timed out).
  uint32_t bend(uint32_t a, uint32_t b, int below = 40) {
    const auto [t, i] = this->find_edge(a, b);
    if (t == kNone || !tris_[t].is_fixed(i)) return kNone;
    const uint32_t u = tris_[t].n[i];
    const uint32_t owner = owner_of(a, b);
    if (owner == kNone) return kNone;
    // The other sides a bend made this piece part of (owner_ names one): w must be within T of
    // each, or its chain, bent with this one, would leave its tolerance (pslg-crossing-stars
    // lost a segment so, bending a piece at a crossing of several segments).
    std::vector<uint32_t> sides{owner};
    if (const auto it = also_.find(edge_key(a, b)); it != also_.end())
      sides.insert(sides.end(), it->second.begin(), it->second.end());
    for (const auto& [x, k, y] : {std::tuple{t, i, u}, std::tuple{u, tris_[u].link(t), t}}) {
      // Beyond lies a kept triangle (flat: the old edge flips away) or none: a ghost, a hole,
      // the carved exterior, or a sliver bent off before (the next vertex of a cluster ulps
      // inside the hull: a chain bends through each in turn).
      const bool flat = kept(y);
      if (!kept(x)) continue;
      const uint32_t w = tris_[x].v[k];
      // And within T of the side itself, not only of the piece's line: pieces bent before
      // are off their side by up to that, and bends of bends would add up past T.
      if (!encroaches(pts_[w], pts_[a], pts_[b]) ||
          !at_rounding_scale(pts_[w], pts_[a], pts_[b], below) || !on_another_segment(w, owner))
        continue;
      if (!std::all_of(sides.begin(), sides.end(), [&](uint32_t side) {
            const std::pair<Point, Point> ends = side_ends(side);
            return within_side(pts_[w], ends.first, ends.second);
          }))
        continue;
      // Off the hull the sliver goes, and with it its corners at a and b: each must keep
      // another kept triangle (two ulp-close vertices on the hull would otherwise leave one
      // in none).
      if (!flat && !(kept_beside(a, x) && kept_beside(b, x))) continue;
      if (!bent_.insert(uint64_t{owner} << 32 | w).second) continue;
      this->set_fixed(t, i, false);
      owner_.erase(edge_key(a, b));
      also_.erase(edge_key(a, b));
      for (uint32_t e : {a, b}) {
        const auto [z, j] = this->find_edge(e, w);
        if (z == kNone) fail("a sliver's edge is no edge (bending a subsegment)");
        this->set_fixed(z, j, true);
        const uint64_t key = edge_key(e, w);
        const auto [it, fresh] = owner_.try_emplace(key, owner);
        for (uint32_t side : sides)
          if (side != it->second) add_also(key, side);
      }
      if (flat) {
        stack_.clear();
        stack_.push_back({t, i});
        flipped_.clear();
        this->legalize_all(&flipped_);
        // During refinement the triangles the flips made are examined like an insertion's
        // (before it, refine() examines every triangle).
        if (refining_)
          for (uint32_t f : flipped_) examine(f);
      } else {
        eaten_[x] = 1;
      }
      ++rstats_.bent;
      // During refinement the new pieces (both end at w) are tested, and the triangles around
      // w examined, as an insertion's are.
      if (refining_) after_insert(w);
      return w;
    }
    return kNone;
  }

  // A shared piece (a, b) split at v leaves two pieces of the same sides.
  void share_pieces(uint32_t a, uint32_t b, uint32_t v) {
    const auto it = also_.find(edge_key(a, b));
    if (it == also_.end()) return;
    const std::vector<uint32_t> sides = std::move(it->second);
    also_.erase(it);
    for (const uint64_t key : {edge_key(a, v), edge_key(v, b)})
      for (uint32_t side : sides) add_also(key, side);
  }

  void add_also(uint64_t key, uint32_t side) {
    if (owner_of(static_cast<uint32_t>(key >> 32), static_cast<uint32_t>(key & 0xffffffffu)) == side)
      return;
    std::vector<uint32_t>& list = also_[key];
    if (std::find(list.begin(), list.end(), side) == list.end()) list.push_back(side);
  }

  // Whether a kept triangle other than x has vertex v.
  bool kept_beside(uint32_t v, uint32_t x) {
    bool found = false;
    this->rotate(v, [&](uint32_t t) { return found = t != x && kept(t); });
    return found;
  }

  // Whether a fixed edge of another input segment ends at v: v is on that segment (an end of
  // it, or a crossing), which is what lets a chain pass v off its own segment (the constraints
  // checker's rule: a lone input vertex an ulp from a segment is no reason to bend it).
  bool on_another_segment(uint32_t v, uint32_t owner) {
    bool found = false;
    this->rotate(v, [&](uint32_t t) {
      const Tri& T = tris_[t];
      const int k = T.index(v);
      for (int e : {next3(k), prev3(k)}) {
        if (!T.is_fixed(e)) continue;
        const uint32_t o = owner_of(T.v[next3(e)], T.v[prev3(e)]);
        if (o != owner && o < kHullSide) found = true;
      }
      return found;
    });
    return found;
  }

  // The (subsegment, apex) pairs that encroached() passed over and that are still there: the
  // triangles between are left as they are, and the count says so (refine.h).
  void count_ulp_apexes() {
    for (uint32_t t = 0; t < tris_.size(); ++t) {
      if (!kept(t)) continue;
      for (int i = 0; i < 3; ++i) {
        if (!tris_[t].is_fixed(i)) continue;
        const Point &w = pts_[tris_[t].v[i]], &a = pts_[tris_[t].v[next3(i)]],
                    &b = pts_[tris_[t].v[prev3(i)]];
        if (encroaches(w, a, b) && at_rounding_scale(w, a, b)) ++rstats_.ulp_apexes;
      }
    }
  }

  void unprotect() {
    std::vector<uint64_t> hull;
    for (const auto& [key, owner] : owner_)
      if (owner >= kHullSide && owner != kNone) hull.push_back(key);
    for (uint64_t key : hull) {
      const auto [t, i] = this->find_edge(static_cast<uint32_t>(key >> 32),
                                          static_cast<uint32_t>(key & 0xffffffffu));
      if (t == kNone) fail("a protected hull edge is no edge");
      // A piece a bend made part of an input segment too stays fixed, as that segment's.
      if (const auto it = also_.find(key); it != also_.end()) {
        const auto segment = std::find_if(it->second.begin(), it->second.end(),
                                          [](uint32_t side) { return side < kHullSide; });
        if (segment != it->second.end()) {  // output() lists it, a fixed edge
          owner_[key] = *segment;
          continue;
        }
      }
      this->set_fixed(t, i, false);
      owner_.erase(key);
      // A piece between a sliver bent off the hull and the outside borders the domain no more.
      if (!kept(t) && !kept(tris_[t].n[i])) continue;
      hull_pieces_.push_back({static_cast<uint32_t>(key >> 32), static_cast<uint32_t>(key & 0xffffffffu)});
    }
  }

  void report() const {
    const RefineStats& s = rstats_;
    auto say = [&](const std::string& what) {
      if (options_.warn) options_.warn("refine: " + what);
    };
    if (s.stopped)
      say("stopped at the Steiner budget of " + std::to_string(options_.max_steiner) +
          " points (--max-steiner): triangles may remain below the bounds");
    if (s.corners)
      say(std::to_string(s.corners) +
          " triangles left below the angle bound at corners between two input segments (the "
          "input's own angle)");
    if (s.rungs)
      say(std::to_string(s.rungs) +
          " triangles left below the angle bound as rungs across input angles below 60 degrees "
          "(their shortest edge joins two sides of such an angle, near its apex)");
    if (s.flat)
      say(std::to_string(s.flat) +
          " bad triangles left within 2^-40 of their coordinates of two segments not on one line "
          "(closer than that there: a feature at the scale of rounding)");
    if (s.unplaceable)
      say(std::to_string(s.unplaceable) +
          " bad triangles left: their new point fell outside the domain, on a vertex, or could "
          "not be placed, or their shortest edge is below 2^-44 of their coordinates");
    if (s.bent)
      say(std::to_string(s.bent) +
          " subsegments bent through a vertex within 2^-40 of their coordinates from their line "
          "(a segment ending an ulp from another; the chain stays within the checkers' "
          "tolerance)");
    if (s.ulp_apexes)
      say(std::to_string(s.ulp_apexes) +
          " subsegments left encroached by a vertex within 2^-40 of their coordinates from their "
          "line (at the scale of rounding: splits would follow it down to an ulp)");
    if (s.inward)
      say(std::to_string(s.inward) +
          " subsegments on the domain's boundary split a few ulps inside it (no rounded point "
          "on their line keeps the sliver beyond them counter-clockwise); the new sliver left "
          "the domain, within the checkers' tolerance of the boundary");
    if (s.unsplittable)
      say(std::to_string(s.unsplittable) +
          " encroached subsegments left: at the scale of rounding (below 2^-44 of their "
          "coordinates), or no rounded split point keeps the triangles beside them "
          "counter-clockwise");
  }

  // ---- shape (floating point, margins toward refining) ----------------------------------

  Shape shape(uint32_t t) const {
    const Tri& T = tris_[t];
    const Point &a = pts_[T.v[0]], &b = pts_[T.v[1]], &c = pts_[T.v[2]];
    // Edge vectors scaled by a power of two (exact) so that squares neither overflow nor
    // vanish; angles do not change, and the area is scaled back.
    double d[3][2] = {{c.x - b.x, c.y - b.y}, {a.x - c.x, a.y - c.y}, {b.x - a.x, b.y - a.y}};
    double big = 0;
    for (auto& e : d) big = std::max({big, std::abs(e[0]), std::abs(e[1])});
    Shape s;
    if (!(big > 0) || !std::isfinite(big)) return s;
    const int e = std::ilogb(big);
    for (auto& v : d) v[0] = std::ldexp(v[0], -e), v[1] = std::ldexp(v[1], -e);
    // The angle at corner k lies between the edges leaving it: -d[k+2] and d[k+1].
    s.angle = std::numbers::pi;
    // d[k] lies opposite corner k; at corner k the edges lead to v[k+1] (d[k+2]) and to v[k+2]
    // (-d[k+1]).
    for (int k = 0; k < 3; ++k) {
      const double ux = d[prev3(k)][0], uy = d[prev3(k)][1];
      const double vx = -d[next3(k)][0], vy = -d[next3(k)][1];
      const double ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
      if (ang < s.angle) s.angle = ang, s.smallest = k;
    }
    const double cross = d[2][0] * (-d[1][1]) - d[2][1] * (-d[1][0]);
    s.area = std::ldexp(std::abs(cross) / 2, 2 * e);
    s.shortest = e + std::log2(std::hypot(d[s.smallest][0], d[s.smallest][1]));
    s.angle_bad = bound_rad_ > 0 && s.angle < bound_rad_ + 1e-9;
    s.area_bad = options_.max_area > 0 && s.area > options_.max_area * (1 - 1e-12);
    return s;
  }

  void consider(uint32_t t) {
    if (!kept(t)) return;
    const Shape s = shape(t);
    if (!s.angle_bad && !s.area_bad) return;
    bad_.push(bad_entry(t, s));
  }

  Bad bad_entry(uint32_t t, const Shape& s) const {
    return s.angle_bad ? Bad{false, s.shortest, t, tris_[t].v}
                       : Bad{true, options_.max_area / s.area, t, tris_[t].v};
  }

  // Strictly inside the diametral circle of (a, b): the angle a w b is obtuse.
  bool encroaches(const Point& w, const Point& a, const Point& b) const {
    return (a.x - w.x) * (b.x - w.x) + (a.y - w.y) * (b.y - w.y) < 0;
  }

  // Whether w lies within 2^-40 of the largest coordinate of the line through a and b: at the
  // scale of rounding (the checkers' tolerance T), where doubles cannot separate it from the
  // segment. Floating point on edge vectors scaled by a power of two.
  static bool at_rounding_scale(const Point& w, const Point& a, const Point& b, int below = 40) {
    double dx = b.x - a.x, dy = b.y - a.y, wx = w.x - a.x, wy = w.y - a.y;
    const double m = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
    const double big = std::max({std::abs(dx), std::abs(dy), std::abs(wx), std::abs(wy)});
    if (!(big > 0) || !std::isfinite(big) || !std::isfinite(m)) return false;
    const int e = std::ilogb(big);
    dx = std::ldexp(dx, -e), dy = std::ldexp(dy, -e), wx = std::ldexp(wx, -e), wy = std::ldexp(wy, -e);
    const double distance = std::ldexp(std::abs(dx * wy - dy * wx) / std::hypot(dx, dy), e);
    return distance <= std::ldexp(m, -below);
  }

  // An apex at the scale of rounding from the subsegment's line does not count: a vertex an
  // ulp from a segment (a segment ending on another, bundles of segments ulps apart) would
  // have it split down to an ulp, which no split point can follow.
  bool encroached(uint32_t a, uint32_t b) {
    const auto [t, i] = this->find_edge(a, b);
    if (t == kNone || !tris_[t].is_fixed(i)) return false;
    const uint32_t u = tris_[t].n[i];
    for (const auto& [x, k] : {std::pair{t, i}, std::pair{u, tris_[u].link(t)}}) {
      if (!kept(x)) continue;
      const Point& w = pts_[tris_[x].v[k]];
      if (encroaches(w, pts_[a], pts_[b]) && !at_rounding_scale(w, pts_[a], pts_[b])) return true;
    }
    return false;
  }

  // The fixed edges of the triangles around v (after an insertion there) are re-tested, and
  // the kept triangles around it re-examined.
  void after_insert(uint32_t v) {
    this->rotate(v, [&](uint32_t t) {
      examine(t);
      return false;
    });
  }

  // A kept triangle that changed (or is seen first) is queued if bad, and its fixed edges are
  // queued for the encroachment test.
  void examine(uint32_t t) {
    if (!kept(t)) return;
    consider(t);
    const Tri& T = tris_[t];
    for (int i = 0; i < 3; ++i)
      if (T.is_fixed(i)) segments_.push_back({T.v[next3(i)], T.v[prev3(i)]});
  }

  uint32_t add_vertex(const Point& p, uint32_t on_segment) {
    pts_.push_back(p);
    vtri_.push_back(kNone);
    vseg_.push_back(on_segment);
    ++steiner_;
    return static_cast<uint32_t>(pts_.size() - 1);
  }

  void inherit(std::size_t before, std::initializer_list<uint32_t> parents) {
    eaten_.resize(tris_.size(), 0);
    std::size_t k = before;
    for (uint32_t p : parents) eaten_[k++] = eaten_[p];
  }

  bool budget_left() {
    if (steiner_ < options_.max_steiner) return true;
    rstats_.stopped = true;
    return false;
  }

  // ---- splitting subsegments -------------------------------------------------------------

  static Point along(const Point& a, const Point& b, double f) {
    Point p{a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      p = {a.x * (1 - f) + b.x * f, a.y * (1 - f) + b.y * f};
    return p;
  }

  // The midpoint, or the concentric-shell point when exactly one end was there before
  // refinement (an input vertex or a crossing): the power of two of the distance from it
  // nearest half the length, between 0.35 and 0.71 of the way.
  Point split_point(uint32_t a, uint32_t b) const {
    const Point &pa = pts_[a], &pb = pts_[b];
    const Point mid{std::midpoint(pa.x, pb.x), std::midpoint(pa.y, pb.y)};
    // Shells around the end that existed before refinement; when both did, around the apex
    // of a small input angle if one end is one (so the first split is on a shell too).
    bool from_a;
    if ((a < base_) != (b < base_))
      from_a = a < base_;
    else if (a < base_ && (apex(a) || apex(b)))
      from_a = apex(a);
    else
      return mid;
    const Point &from = from_a ? pa : pb, &to = from_a ? pb : pa;
    const double length = std::hypot(to.x - from.x, to.y - from.y);
    if (!std::isfinite(length) || !(length > 0)) return mid;
    const double d = std::ldexp(1.0, static_cast<int>(std::lround(std::log2(length / 2))));
    const double f = d / length;
    if (!(f > 0.3 && f < 0.75)) return mid;
    return along(from, to, f);
  }

  // Whether q may split edge i of solid t: distinct from its ends, and every solid triangle
  // of the split strictly counter-clockwise (the kernel's signs).
  bool valid_split(uint32_t t, int i, const Point& q) const {
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) return false;
    const Tri& T = tris_[t];
    const uint32_t a = T.v[i], b = T.v[next3(i)], c = T.v[prev3(i)];
    if (q == pts_[b] || q == pts_[c]) return false;
    if (K::orient2d(pts_[a], pts_[b], q) <= 0 || K::orient2d(pts_[a], q, pts_[c]) <= 0)
      return false;
    const Tri& U = tris_[T.n[i]];
    const uint32_t d = U.v[U.link(t)];
    if (d == kGhost) return true;
    return K::orient2d(pts_[d], pts_[c], q) > 0 && K::orient2d(pts_[d], q, pts_[b]) > 0;
  }

  bool split_segment(uint32_t a, uint32_t b) {
    auto [t, i] = this->find_edge(a, b);
    if (t == kNone || !tris_[t].is_fixed(i)) return false;
    if (tris_[t].ghost()) {
      const uint32_t s = tris_[t].n[i];
      i = tris_[s].link(t);
      t = s;
    }
    // A subsegment at the scale of rounding (below 2^-44 of its coordinates, about a thousand
    // ulps) is not split: its neighbourhood is a feature doubles cannot resolve (a segment
    // ending a few ulps from another), and splitting there only cascades toward an ulp.
    const Point &ea = pts_[a], &eb = pts_[b];
    const double scale = std::max({std::abs(ea.x), std::abs(ea.y), std::abs(eb.x), std::abs(eb.y)});
    if (std::max(std::abs(ea.x - eb.x), std::abs(ea.y - eb.y)) < std::ldexp(scale, -44)) {
      ++rstats_.unsplittable;
      return false;
    }
    if (!budget_left()) return false;
    // The split point, or among its neighbours one ulp away a point exactly on the edge's line
    // (the chain then stays exact), or any neighbour that keeps the triangles turning.
    const Point p = split_point(a, b);
    const Point& pb = pts_[tris_[t].v[next3(i)]];
    const Point& pc = pts_[tris_[t].v[prev3(i)]];
    std::vector<Point> candidates;
    for (double dx : {0.0, -1.0, 1.0})
      for (double dy : {0.0, -1.0, 1.0}) {
        Point q = p;
        if (dx != 0) q.x = std::nextafter(p.x, dx * INFINITY);
        if (dy != 0) q.y = std::nextafter(p.y, dy * INFINITY);
        candidates.push_back(q);
      }
    // On the hull (a ghost beyond), a point strictly inside would leave a sliver between the
    // hull and the mesh: only points on the line or outside it (by an ulp) are taken there.
    const Tri& beyond = tris_[tris_[t].n[i]];
    const bool hull = beyond.ghost();
    const Point* chosen = nullptr;
    for (const Point& q : candidates)
      if (K::orient2d(pb, pc, q) == 0 && valid_split(t, i, q)) {
        chosen = &q;
        break;
      }
    if (!chosen)
      for (const Point& q : candidates)
        if ((!hull || K::orient2d(pb, pc, q) < 0) && valid_split(t, i, q)) {
          chosen = &q;
          break;
        }
    if (!chosen) {
      uint32_t x = t;
      int k = i;
      if (!kept(x)) {
        const uint32_t y = tris_[x].n[k];
        k = tris_[y].link(x);
        x = y;
      }
      if (kept(x) && !kept(tris_[x].n[k]) && split_inward(x, k, candidates)) return true;
      if (bend(a, b) != kNone) return true;
      // Or a sliver beside it has another fixed edge that a vertex of the sliver lies beside at
      // the scale of rounding (two chains of a bundle leaving one vertex): that edge bends
      // through it, and the sliver goes.
      for (const auto& [x2, k2] : {std::pair{t, i}, std::pair{tris_[t].n[i], tris_[tris_[t].n[i]].link(t)}}) {
        if (!kept(x2)) continue;
        const Tri X = tris_[x2];
        for (int e : {next3(k2), prev3(k2)}) {
          if (!X.is_fixed(e)) continue;
          if (bend(X.v[next3(e)], X.v[prev3(e)]) != kNone) return true;
        }
      }
      ++rstats_.unsplittable;
      return false;
    }
    const uint32_t owner = owner_of(a, b);
    const uint32_t u = tris_[t].n[i];
    const uint32_t id = add_vertex(*chosen, owner);
    const std::size_t before = tris_.size();
    stack_.clear();
    this->split_edge(t, i, id);
    inherit(before, {t, u});
    share_pieces(a, b, id);
    this->legalize_around(id, rstats_.cdt.segment_flips);
    legalize_star(id);
    last_ = vtri_[id];
    ++rstats_.splits;
    after_insert(id);
    bend_beside(id);
    return true;
  }

  // Whether p and q differ by at most 2^-below of their largest |coordinate| in each
  // coordinate (floating point).
  static bool ulps_apart(const Point& p, const Point& q, int below) {
    const double m = std::max({std::abs(p.x), std::abs(p.y), std::abs(q.x), std::abs(q.y)});
    return std::max(std::abs(p.x - q.x), std::abs(p.y - q.y)) <= std::ldexp(m, -below);
  }

  // Where a side leaves o through its next chain vertex x: the end of the side beyond x (by the
  // sign of (x - o)·(e1 - e0)), or, when o lies within 2^-40 of its coordinates of an end
  // (in each coordinate), the other end, whichever way the first piece was bent.
  Point toward(uint32_t side, const Point& o, const Point& x) const {
    const auto [e0, e1] = side_ends(side);
    if (ulps_apart(o, e0, 40)) return e1;
    if (ulps_apart(o, e1, 40)) return e0;
    return (x.x - o.x) * (e1.x - e0.x) + (x.y - o.y) * (e1.y - e0.y) >= 0 ? e1 : e0;
  }

  // The vertices that existed before refinement, joined to v and within 2^-41 of their
  // coordinates of it in each coordinate (so within 2^-40.5 < T in distance, as the checker's
  // apexes within T of both segments are).
  std::vector<uint32_t> cluster_of(uint32_t v) {
    std::vector<uint32_t> near;
    this->rotate(v, [&](uint32_t t) {
      for (uint32_t w : tris_[t].v)
        if (w != v && w != kGhost && w < base_ && ulps_apart(pts_[v], pts_[w], 41) &&
            std::find(near.begin(), near.end(), w) == near.end())
          near.push_back(w);
      return false;
    });
    return near;
  }

  // A subsegment on the domain's boundary (not kept beyond: the hull, a hole, the outside)
  // whose every rounded split point would turn the triangle beyond over: that triangle is a
  // sliver a few ulps thin (the hull bent through a segment end an ulp inside it, bend above).
  // The subsegment is bent instead through a candidate strictly inside the kept triangle t
  // beside it, and the new sliver between them leaves the domain: a pocket a few ulps deep
  // beside the boundary, within the checkers' tolerance of it, like the one beyond (on
  // pslg-near-crossing with --convex-hull a 9.1 degree triangle on such a piece was left
  // unfixed). False when no candidate lies strictly inside t. t is kept, the triangle beyond
  // edge i is not.
  bool split_inward(uint32_t t, int i, const std::vector<Point>& candidates) {
    const Tri T = tris_[t];
    const uint32_t a = T.v[i], b = T.v[next3(i)], c = T.v[prev3(i)];
    // Beside a cluster of vertices an ulp apart (ends of nearly parallel segments) too: the
    // shells there follow the cluster as one apex (find_apexes), so the splits no longer chase
    // each other down into it (a 10-point bundle had grown from 17 vertices to 348 before).
    const Point* chosen = nullptr;
    for (const Point& q : candidates)
      if (K::orient2d(pts_[b], pts_[c], q) > 0 && K::orient2d(pts_[a], pts_[b], q) > 0 &&
          K::orient2d(pts_[c], pts_[a], q) > 0) {
        chosen = &q;
        break;
      }
    if (!chosen) return false;
    const uint32_t owner = owner_of(b, c);
    const uint32_t id = add_vertex(*chosen, owner);
    const std::size_t before = tris_.size();
    stack_.clear();
    this->split_triangle(t, id);
    inherit(before, {t, t});
    // The pieces are fixed before any flip, and (b, c) stays fixed until the sliver is eaten:
    // no flip may cross the new boundary or leave the sliver.
    for (uint32_t e : {b, c}) {
      const auto [z, j] = this->find_edge(e, id);
      if (z == kNone) fail("an inward split point's spoke is no edge");
      this->set_fixed(z, j, true);
      owner_.try_emplace(edge_key(e, id), owner);
    }
    share_pieces(b, c, id);
    this->legalize_around(id, rstats_.cdt.segment_flips);
    legalize_star(id);
    auto [z, j] = this->find_edge(b, c);
    if (z == kNone) fail("a subsegment split inward is no edge");
    if (tris_[z].v[j] != id) {
      const uint32_t y = tris_[z].n[j];
      j = tris_[y].link(z);
      z = y;
    }
    if (tris_[z].v[j] != id) fail("the sliver of an inward split is not beside its subsegment");
    eaten_[z] = 1;
    this->set_fixed(z, j, false);
    owner_.erase(edge_key(b, c));
    last_ = vtri_[id];
    ++rstats_.splits;
    ++rstats_.inward;
    after_insert(id);
    return true;
  }

  // Lawson (legalize_all) from the spokes of a split point v, after legalize_around has made the
  // edges opposite v legal. legalize_around tests only those, which suffices for a point inside
  // the triangles it splits; a split point rounded off its edge beside a nearly flat triangle
  // may lie outside that triangle's circumcircle (whose arc beyond the edge is closer than an
  // ulp), and a spoke to it is then not locally Delaunay (the fuzz_refine finding
  // overlap-not-cdt-c6b9, near two segments that overlap within ulps). Restores (R2); the
  // flipped triangles are re-examined for (R3).
  void legalize_star(uint32_t v) {
    stack_.clear();
    // Each spoke once: in the counter-clockwise triangle t with v = t.v[k], the edge opposite
    // t.v[next3(k)] is the spoke to t.v[prev3(k)].
    this->rotate(v, [&](uint32_t t) {
      stack_.push_back({t, next3(tris_[t].index(v))});
      return false;
    });
    std::vector<uint32_t> changed;
    this->legalize_all(&changed);
    for (uint32_t t : changed) {
      if (!kept(t)) continue;
      consider(t);
      const Tri& T = tris_[t];
      for (int i = 0; i < 3; ++i)
        if (T.is_fixed(i)) segments_.push_back({T.v[next3(i)], T.v[prev3(i)]});
    }
  }

  // ---- bad triangles ---------------------------------------------------------------------

  // The apexes: input vertices where two input segments meet below 60 degrees (where Ruppert's
  // termination argument fails; splits around them follow concentric shells from the start).
  // Vertex v is an input vertex where two segments meet below 60 degrees.
  bool apex(uint32_t v) const { return v < apex_.size() && apex_[v]; }

  // After protect(), from the mesh: at every vertex that existed before refinement (an input
  // vertex or a crossing), the fixed edges leaving it, by side; two sides leaving at an angle
  // below 60 degrees make the vertex an apex, where they meet (meet_).
  // A side leaves v toward the end of its segment beyond the next chain vertex (toward), not
  // toward that vertex: a chain bent through a vertex an ulp away (a cluster of segment ends
  // ulps apart, at the end of a bundle) leaves in a direction that rounding chose, and the
  // small angles at the cluster went unseen (a cascade of 1.5·10^4 points beside one on
  // pslg-nearly-parallel).
  void find_apexes() {
    apex_.assign(pts_.size(), 0);
    std::vector<std::pair<Point, uint32_t>> out;  // (the side's far end, side)
    for (uint32_t v = 0; v < base_; ++v) {
      if (vtri_[v] == kNone) continue;
      out.clear();
      const Point& o = pts_[v];
      auto sides_at = [&](uint32_t w) {
        this->rotate(w, [&](uint32_t t) {
          const Tri& T = tris_[t];
          const int k = T.index(w);
          if (!T.is_fixed(prev3(k))) return false;
          const uint32_t side = owner_of(w, T.v[next3(k)]);
          if (side == kNone) return false;
          out.push_back({toward(side, o, pts_[T.v[next3(k)]]), side});
          return false;
        });
      };
      sides_at(v);
      // And the sides leaving the vertices of v's cluster (cluster_of: segment ends ulps
      // apart): they meet at v as far as any split can tell.
      for (uint32_t w : cluster_of(v)) sides_at(w);
      for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t j = i + 1; j < out.size(); ++j) {
          if (out[i].second == out[j].second) continue;
          const Point &x = out[i].first, &y = out[j].first;
          const double ux = x.x - o.x, uy = x.y - o.y, wx = y.x - o.x, wy = y.y - o.y;
          const double angle = std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy);
          if (!(angle < std::numbers::pi / 3 + 1e-9)) continue;  // a margin toward shells
          apex_[v] = 1;
          meet_.try_emplace(edge_key(out[i].second, out[j].second), v);
        }
    }
  }

  // The rung rule (refine.h; the min-angle checker's excuse, properties/check.h) in floating
  // point with margins toward refining: p and q were split onto two sides that meet at an apex
  // a (a common end or their crossing) below 60 degrees, the angle p a q is below 60 degrees,
  // one of p, q is at most twice as far from a as the other, and r (the corner of the small
  // angle) is no farther from a than twice the farther of them.
  bool rung(uint32_t r, uint32_t p, uint32_t q) const {
    if (p < base_ || q < base_) return false;
    const uint32_t s1 = vseg_[p], s2 = vseg_[q];
    if (s1 == kNone || s2 == kNone || s1 == s2) return false;
    const auto it = meet_.find(edge_key(s1, s2));
    if (it == meet_.end()) return false;
    const uint32_t a = it->second;
    const Point &pa = pts_[a], &u = pts_[p], &w = pts_[q];
    const double ux = u.x - pa.x, uy = u.y - pa.y, wx = w.x - pa.x, wy = w.y - pa.y;
    if (!(std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) < std::numbers::pi / 3 - 1e-9))
      return false;
    const double dp = std::hypot(pts_[p].x - pa.x, pts_[p].y - pa.y);
    const double dq = std::hypot(pts_[q].x - pa.x, pts_[q].y - pa.y);
    const double dr = std::hypot(pts_[r].x - pa.x, pts_[r].y - pa.y);
    constexpr double kMargin = 1 - 1e-9;
    return dp > 0 && dq > 0 && dp <= 2 * dq * kMargin && dq <= 2 * dp * kMargin &&
           dr <= 2 * std::max(dp, dq) * kMargin;
  }

  // The corner at v of triangle t lies between two fixed edges of different input segments:
  // its angle is the PSLG's own, and no insertion can widen it.
  bool input_corner(const Tri& T, int k) const {
    const uint32_t v = T.v[k], p = T.v[next3(k)], q = T.v[prev3(k)];
    if (!T.is_fixed(prev3(k)) || !T.is_fixed(next3(k))) return false;  // edges (v, p), (q, v)
    // Two pieces of one side meet at 180 degrees, never below the bound.
    return owner_of(v, p) != owner_of(q, v);
  }

  // The ends of a side: an input segment's, or a protected hull edge's as it was protected.
  std::pair<Point, Point> side_ends(uint32_t owner) const {
    if (owner >= kHullSide) return hull_ends_[owner - kHullSide];
    const auto [i, j] = input_.segments[owner];
    return {input_.points[i], input_.points[j]};
  }

  // Whether w lies within 2^-40 (less a margin of 2^-6 of it, toward refining) of the largest
  // coordinate of a and b from the segment [a, b]: inside the checkers' tolerance T of it,
  // whose M also counts w and which adds 2^-1060. The builder's distance_to_piece on the points
  // scaled by a power of two; its error, a few 2^-53 of the coordinates, is far inside the
  // margin.
  static bool within_side(const Point& w, const Point& a, const Point& b) {
    const double m = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
    const double big = std::max({m, std::abs(w.x), std::abs(w.y)});
    if (!std::isfinite(big)) return false;
    if (!(big > 0)) return true;  // all at the origin
    const int e = std::ilogb(big);
    auto s = [e](const Point& r) { return Point{std::ldexp(r.x, -e), std::ldexp(r.y, -e)}; };
    return B::distance_to_piece(s(w), s(a), s(b)) <= std::ldexp(m, -40 - e) * (1 - 0x1p-6);
  }

  // A feature at the scale of rounding: all three corners within T of two sides not on one
  // line, which are closer than 2T there (where they cross or meet, or along segments ulps
  // apart). No point placed there separates them: on a 100-point pslg-nearly-parallel the
  // circumcentres and splits of such triangles spent the whole Steiner budget within 2^-28 of
  // one tangle of shallow crossings. The checker has no rule of its own for these: its rungs
  // (an apex at any used vertex within T of both segments) and corners excused every one we
  // measured; one they do not is a violation, which fuzz_refine allows only where refine
  // counted a give-up (flat is one). The sides tried are those of the triangle's fixed edges
  // and of the corners (a split's side, or the fixed edges at a vertex that existed before
  // refinement).
  bool flat_between_sides(const Tri& T) {
    std::array<uint32_t, 12> sides;
    std::size_t n = 0;
    auto add = [&](uint32_t owner) {
      if (owner == kNone || n == sides.size()) return;
      if (std::find(sides.begin(), sides.begin() + n, owner) == sides.begin() + n) sides[n++] = owner;
    };
    for (int i = 0; i < 3; ++i)
      if (T.is_fixed(i)) add(owner_of(T.v[next3(i)], T.v[prev3(i)]));
    for (uint32_t v : T.v) {
      if (v >= base_) {
        add(vseg_[v]);
        continue;
      }
      this->rotate(v, [&](uint32_t t) {
        const Tri& X = tris_[t];
        const int k = X.index(v);
        if (X.is_fixed(prev3(k))) add(owner_of(v, X.v[next3(k)]));
        return false;
      });
    }
    std::size_t m = 0;  // the sides every corner is within T of, kept at the front
    for (std::size_t i = 0; i < n; ++i) {
      const std::pair<Point, Point> ends = side_ends(sides[i]);
      if (std::all_of(T.v.begin(), T.v.end(),
                      [&](uint32_t v) { return within_side(pts_[v], ends.first, ends.second); }))
        sides[m++] = sides[i];
    }
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = i + 1; j < m; ++j) {
        const auto [a1, b1] = side_ends(sides[i]);
        const auto [a2, b2] = side_ends(sides[j]);
        if (K::orient2d(a1, b1, a2) != 0 || K::orient2d(a1, b1, b2) != 0) return true;
      }
    return false;
  }

  // From a, in edge vectors scaled by a power of two (exact), so that the squares neither
  // overflow nor vanish; the offset is scaled back.
  static Point circumcentre(const Point& a, const Point& b, const Point& c) {
    double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
    const double big = std::max({std::abs(bx), std::abs(by), std::abs(cx), std::abs(cy)});
    if (!(big > 0) || !std::isfinite(big)) return {NAN, NAN};
    const int e = std::ilogb(big);
    bx = std::ldexp(bx, -e), by = std::ldexp(by, -e), cx = std::ldexp(cx, -e), cy = std::ldexp(cy, -e);
    const double d = 2 * (bx * cy - by * cx);
    const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    return {a.x + std::ldexp((cy * b2 - by * c2) / d, e), a.y + std::ldexp((bx * c2 - cx * b2) / d, e)};
  }

  // Encroached fixed edges that a point at `at` would see: those bounding the cavity of the
  // triangles whose circumcircle holds c, grown from `start` across unfixed edges.
  std::vector<std::pair<uint32_t, uint32_t>> encroached_by(const Point& c, uint32_t start) {
    std::vector<std::pair<uint32_t, uint32_t>> found;
    cavity_.clear();
    cavity_.push_back(start);
    seen_.push_back(start);
    mark_[start] = 1;
    for (std::size_t k = 0; k < cavity_.size(); ++k) {
      const Tri T = tris_[cavity_[k]];
      for (int i = 0; i < 3; ++i) {
        const uint32_t a = T.v[next3(i)], b = T.v[prev3(i)], u = T.n[i];
        if (T.is_fixed(i)) {
          if (encroaches(c, pts_[a], pts_[b])) found.push_back({a, b});
          continue;
        }
        if (!kept(u) || mark_[u]) continue;
        const Tri& U = tris_[u];
        if (K::incircle(pts_[U.v[0]], pts_[U.v[1]], pts_[U.v[2]], c) > 0) {
          mark_[u] = 1;
          seen_.push_back(u);
          cavity_.push_back(u);
        }
      }
    }
    for (uint32_t t : seen_) mark_[t] = 0;
    seen_.clear();
    return found;
  }

  // The first fixed edge that the segment from t's centroid to c crosses (a straight walk
  // through the triangles it passes), or {kNone, kNone} when c is reached without one. Signs
  // are the kernel's; the centroid is rounded, which only moves the start inside t.
  std::pair<uint32_t, uint32_t> blocking_subsegment(uint32_t t, const Point& c) {
    const Tri& T0 = tris_[t];
    const Point &a = pts_[T0.v[0]], &b = pts_[T0.v[1]], &d = pts_[T0.v[2]];
    const Point g{a.x / 3 + b.x / 3 + d.x / 3, a.y / 3 + b.y / 3 + d.y / 3};
    uint32_t x = t, from = kNone;
    const uint64_t limit = this->budget();
    for (uint64_t step = 0; step < limit; ++step) {
      const Tri& X = tris_[x];
      int exit = -1;
      for (int i = 0; i < 3 && exit < 0; ++i) {
        if (X.n[i] == from) continue;
        const Point &p = pts_[X.v[next3(i)]], &q = pts_[X.v[prev3(i)]];
        if (K::orient2d(p, q, c) >= 0) continue;  // c is not beyond this edge
        if (K::orient2d(g, c, p) * K::orient2d(g, c, q) <= 0) exit = i;
      }
      if (exit < 0) return {kNone, kNone};  // c is in x (or on its boundary)
      if (X.is_fixed(exit)) return {X.v[next3(exit)], X.v[prev3(exit)]};
      from = x;
      x = X.n[exit];
      if (tris_[x].ghost()) return {kNone, kNone};
    }
    return {kNone, kNone};
  }

  void fix_triangle(uint32_t t) {
    // Eaten since it was queued (a bend or an inward split took it out of the domain).
    if (!kept(t)) return;
    const Shape s = shape(t);
    if (!s.angle_bad && !s.area_bad) return;
    const Tri T = tris_[t];
    const uint32_t r = T.v[s.smallest], p = T.v[next3(s.smallest)], q = T.v[prev3(s.smallest)];
    if (!s.area_bad && input_corner(T, s.smallest)) {
      ++rstats_.corners;
      return;
    }
    if (!s.area_bad && flat_between_sides(T)) {
      ++rstats_.flat;
      return;
    }
    if (!s.area_bad && rung(r, p, q)) {
      ++rstats_.rungs;
      return;
    }
    const Point &pr = pts_[r], &pp = pts_[p], &pq = pts_[q];
    // A shortest edge below 2^-44 of the coordinates, where splits stop too: a feature doubles
    // cannot resolve, and points put there only make more such triangles (bundles of segments
    // ulps apart: 19,508 circumcentres and off-centres within 2^-39 of one point before the
    // Steiner budget stopped a 100-point pslg-nearly-parallel). 16 times below the scale of
    // the guarantee (features of 2^-40 of the coordinates), where Ruppert's edges stay above
    // the local feature size over a constant.
    if (s.angle_bad && !s.area_bad) {
      const double m = std::max({std::abs(pr.x), std::abs(pr.y), std::abs(pp.x), std::abs(pp.y),
                                 std::abs(pq.x), std::abs(pq.y)});
      if (m > 0 && std::isfinite(m) && s.shortest < std::log2(m) - 44) {
        ++rstats_.unplaceable;
        return;
      }
    }
    Point c = circumcentre(pr, pp, pq);
    bool off = false;
    if (s.angle_bad && offconstant_ > 0) {
      // Üngör's off-centre: on the bisector of the shortest edge (p, q), toward r (left of
      // p → q in a counter-clockwise triangle), where the new triangle's apex angle is just
      // above the bound.
      const Point m{std::midpoint(pp.x, pq.x), std::midpoint(pp.y, pq.y)};
      const Point o{m.x - offconstant_ * (pq.y - pp.y), m.y + offconstant_ * (pq.x - pp.x)};
      if (std::hypot(o.x - m.x, o.y - m.y) < std::hypot(c.x - m.x, c.y - m.y)) c = o, off = true;
    }
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) {
      ++rstats_.unplaceable;
      return;
    }
    const Location at = this->locate(c, t);
    uint32_t x = at.t;
    if (at.kind == Location::vertex) {
      ++rstats_.unplaceable;
      return;
    }
    mark_.resize(tris_.size(), 0);
    std::vector<std::pair<uint32_t, uint32_t>> hit;
    if (at.kind == Location::outside || !kept(x)) {
      // Beyond the domain's boundary: the subsegment in the way is split, as for a point hidden
      // behind one (below). Ruppert's rule splits the subsegments the point encroaches, which
      // are normally split by then; not one whose encroaching vertex lies at the scale of
      // rounding from it (encroached()): a vertex ulps inside the hull, behind which a
      // circumcentre falls outside (pslg-nearly-parallel with --convex-hull), and not always
      // inside the diametral circle of the piece in the way (the bundle ends' clusters at 16
      // points: splitting only such pieces left 12 of 30 cases short of the bound).
      const auto blocked = blocking_subsegment(t, c);
      if (blocked.first == kNone) {
        ++rstats_.unplaceable;
        return;
      }
      hit.push_back(blocked);
    } else if (at.kind == Location::edge && tris_[x].is_fixed(at.i))
      hit.push_back({tris_[x].v[next3(at.i)], tris_[x].v[prev3(at.i)]});
    else
      hit = encroached_by(c, x);
    if (hit.empty() && at.kind == Location::edge && kept(tris_[x].n[at.i])) {
      const auto more = encroached_by(c, tris_[x].n[at.i]);
      hit.insert(hit.end(), more.begin(), more.end());
    }
    // A point hidden from t behind a subsegment would leave t in place (no flip crosses a
    // constraint) and t would be dropped unfixed: the subsegment is split instead (Ruppert's
    // rule for a circumcentre behind a segment; an off-centre can be hidden too). Found by
    // fuzz_refine (fuzz-hidden-offcentre-e71c8954.poly).
    if (hit.empty()) {
      const auto blocked = blocking_subsegment(t, c);
      if (blocked.first != kNone) hit.push_back(blocked);
    }
    if (!hit.empty()) {
      bool split = false;
      for (const auto& [a, b] : hit) split = split_segment(a, b) || split;
      if (split && tris_[t].v == T.v) bad_.push(bad_entry(t, s));
      if (!split && !rstats_.stopped) ++rstats_.unplaceable;
      return;
    }
    if (!budget_left()) return;
    const uint32_t id = add_vertex(c, kNone);
    const std::size_t before = tris_.size();
    stack_.clear();
    if (at.kind == Location::inside) {
      this->split_triangle(x, id);
      inherit(before, {x, x});
    } else {
      const uint32_t u = tris_[x].n[at.i];
      this->split_edge(x, at.i, id);
      inherit(before, {x, u});
    }
    this->legalize_around(id, rstats_.cdt.segment_flips);
    last_ = vtri_[id];
    ++(off ? rstats_.offcentres : rstats_.circumcentres);
    after_insert(id);
  }

  void refine() {
    refining_ = true;
    eaten_.resize(tris_.size(), 0);
    for (uint32_t t = 0; t < tris_.size(); ++t) examine(t);
    // Every step pops an entry; entries are pushed by insertions, which the Steiner budget
    // bounds, a few dozen per insertion around an ordinary vertex, by bends, at most one per
    // (side, vertex), and by a failed fix's retry after a split.
    uint64_t steps = 0;
    while (!rstats_.stopped) {
      if (++steps > 64 * (tris_.size() + steiner_) + (uint64_t{1} << 20))
        fail("refinement ran out of its step budget");
      if (!segments_.empty()) {
        const auto [a, b] = segments_.back();
        segments_.pop_back();
        if (encroached(a, b)) split_segment(a, b);
        continue;
      }
      if (bad_.empty()) break;
      const Bad b = bad_.top();
      bad_.pop();
      if (tris_[b.t].v != b.v) continue;  // changed since: re-examined when it was
      fix_triangle(b.t);
    }
  }

  RefineStats& rstats_;
  double bound_rad_ = 0, offconstant_ = 0;
  uint32_t base_ = 0;             // vertices below it existed before refinement
  std::vector<uint32_t> vseg_;    // per vertex: the side (owner) a refinement split put it on
  uint32_t hull_sides_ = 0;       // protected hull edges so far
  std::unordered_set<uint64_t> bent_;  // (owner, vertex) pairs bent (bend): each at most once
  std::vector<uint32_t> flipped_;      // the triangles a bend's flips made
  // Pieces a bend made part of more sides than owner_ names: those others.
  std::unordered_map<uint64_t, std::vector<uint32_t>> also_;
  bool refining_ = false;              // refine() has begun: bends examine what they change
  std::vector<Segment> hull_pieces_;  // the protected hull edges, for the output
  std::vector<std::pair<Point, Point>> hull_ends_;  // per hull side: its ends when protected
  std::vector<uint8_t> apex_;     // per vertex: apex
  std::unordered_map<uint64_t, uint32_t> meet_;  // pair of sides below 60 degrees -> their apex
  std::size_t steiner_ = 0;       // points refinement added
  std::priority_queue<Bad> bad_;
  std::vector<std::pair<uint32_t, uint32_t>> segments_;  // subsegments to test
  std::vector<uint32_t> cavity_, seen_;
  std::vector<uint8_t> mark_;
};

}  // namespace circumspect::impl::cdt_detail
