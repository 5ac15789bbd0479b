// min-angle / max-area: quality bounds, decided exactly.
//
// min-angle: every angle of every triangle is >= the bound (oracle/angle_bound.h: exact tangent
// comparison against a certified enclosure of tan θ). A floating-point filter decides first
// when the computed angle is far from the bound: fl(b − a) has relative error <= 2^-53 per
// component (one rounding of an exact difference), so the computed direction is within
// ~2^-53 rad of the true one; cross, dot and atan2 add a few more ulps. The total is below
// 2^-48 rad; the filter only answers outside a 1e-12 rad band around θ, and only when no
// intermediate can underflow or overflow. Everything else goes to the exact comparison.
//
// The excuse near small input angles (check.h, shared with the refiner). Near an input angle
// below 60° no refinement can promise the bound, so a triangle with an angle below the bound at
// corner r is excused when the edge (p, q) opposite r is a rung across a small input angle:
// input segments s1 = [a, x1] and s2 = [a, x2] with a common endpoint a (input point indices
// after merging duplicates: the same location) meet at a at an angle strictly below 60° (the
// exact AngleBound(60) comparison of the angle x1 a x2), p lies on s1 and q on s2 (exactly or
// within T of oracle::within_tolerance: split points are rounded), p != a and q != a
// (locations), and the rung is local: |ap|² <= 4|aq|² and |aq|² <= 4|ap|² (exact). Either
// orientation (p on s2, q on s1) is the same rung. With refine.h's two clauses:
//   - a may be a used mesh vertex within T of two segments not on one line (their crossing, or
//     an end of one on the other); x1, x2 are then the ends on the sides of p and q;
//   - the corner r is near a: |ar|² <= 4·max(|ap|², |aq|²) (exact).
// Made precise here:
//   - the excuse is of the whole triangle: one corner below the bound that faces a rung is
//     enough (in the rung triangle (a, p, q) with |ap| = 2|aq| at 20°, the corner at p is below
//     25° too, and faces the segment piece a q, which is no rung);
//   - an undecided corner (within 2^-300 of the bound in tangent) is excused by the same rule:
//     either it is below and excused, or it is not below at all;
//   - two segments along one ray (an angle of 0: overlapping input) make no wedge and excuse
//     nothing, and an undecided comparison with 60° is not "strictly below";
//   - only when segments count (every expectation but dt) and there are some: ctx.input's,
//     which for conforming and quality include the hull edges check() adds as segments.
// Every excused triangle is counted in a note naming the apexes a; a triangle below the bound
// that is not excused is a violation as before.
//
// The corner excuse (check.h). A corner r below the bound is also excused when both triangle
// edges at it, (r, p) and (r, q), are constraint edges (ctx.chains: constraints.h, the notion
// domain uses; level manifold) on two different input segments s1 and s2 not on one line: the
// angle is the PSLG's own, and no insertion can widen it. The chains record edges, not their
// segments, so "(r, p) on s" is decided as for a rung's ends: r and p both within T of s (a
// chain's vertices are on its segment or within T of it; an edge with both ends within T of s
// lies within T of it). r is then within T of both segments: their common end or crossing.
// No 60° test and no ratio test. Every corner is tried as a rung first, so a triangle that a
// rung excuses is counted as a rung; the corners get a note of their own, naming the vertices r.
//
// The input-feature excuse (check.h): a corner below the bound facing an edge between two input
// points at different locations within T of each other (the vertices' original numbers are
// input indices and their mesh coordinates the input's). Tried after the rung and the corner.
//
// Cost: nothing until a triangle needs an excuse. Then, once per mesh, the SegmentIndex of the
// tolerance tests; per mesh vertex that ends a candidate rung, once, the segments within T of
// it; per pair of segments, once, where they meet (a common end, or the mesh vertices within T
// of both, found through a MeshGrid along one of them, built on the first such pair); per
// apex and pair of sides, once, the exact 60° comparison. A rung test is then a few length
// comparisons. A corner test is two binary searches in the chain edges (traced on the first
// corner test unless a checker traced them before, as constraints does for quality), then, only
// for two constraint edges, the cached segments within T of its three vertices. The tolerance
// and length tests run behind floating-point filters (proved where defined) that answer only
// outside a band around the exact threshold. Measured before the corner clause (one core of
// the shared development VM, noisy): 2.7·10^5 excused triangles among 4.5·10^5 (9·10^4 small
// angles at input vertices) take 0.66 s against 0.22 s for the plain angle test; 1.8·10^5 at
// 9·10^4 crossings 0.77 s; 2.8·10^4 unexcused ones in 7.2·10^5 triangles add 0.03 s.
//
// max-area: 2·area (the exact orient2d determinant) <= 2·A, with Shewchuk's orient2d error
// bound as the filter and oracle::compare_twice_area behind it.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "oracle/angle_bound.h"
#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/checkers.h"
#include "properties/constraints.h"
#include "properties/mesh_grid.h"
#include "properties/segment_index.h"

namespace circumspect::properties::detail {
namespace {

constexpr double kEps = 0x1p-53;

// True when every nonzero component is in a range where products neither underflow nor
// overflow, so the relative-error argument of the filter holds.
bool tame(double x) { return x == 0 || (std::abs(x) > 1e-140 && std::abs(x) < 1e140); }

enum class Filter { above, below, unsure };

Filter angle_filter(const Point& a, const Point& b, const Point& c, double bound_rad) {
  double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
  if (!(tame(ux) && tame(uy) && tame(vx) && tame(vy))) return Filter::unsure;
  if ((ux == 0 && uy == 0) || (vx == 0 && vy == 0)) return Filter::unsure;
  double phi = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  if (phi > bound_rad + 1e-12) return Filter::above;
  if (phi < bound_rad - 1e-12) return Filter::below;
  return Filter::unsure;
}

std::string degrees_text(double deg) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", deg);
  return buf;
}

// Floating-point filters for the rung's exact tests, each answering only where a bound proves
// the answer. Common ground: a difference of two doubles is exact when it is 0 or subnormal and
// has relative error <= ε = 2^-53 otherwise, so when every computed difference is 0 or within
// [2^-400, 2^400] (`modest`), no product or sum below can overflow or underflow and every
// operation adds one relative error <= ε.
bool modest(double x) { return x == 0 || (std::abs(x) >= 0x1p-400 && std::abs(x) <= 0x1p400); }

// sign(|p - a|² - 4|q - a|²) (oracle::compare_twice_distance), or 0 when unsure. Each computed
// squared length is within a factor (1 ± ε)^4 of the exact one (two rounded differences, a
// square, a sum; ×4 is exact), so the two are apart once one exceeds the other by (1 + 2^-40).
int twice_distance_filter(const Point& a, const Point& p, const Point& q) {
  const double px = p.x - a.x, py = p.y - a.y, qx = q.x - a.x, qy = q.y - a.y;
  if (!(modest(px) && modest(py) && modest(qx) && modest(qy))) return 0;
  const double lp = px * px + py * py, lq4 = 4 * (qx * qx + qy * qy);
  constexpr double kMargin = 1 + 0x1p-40;
  if (lp > lq4 * kMargin) return 1;
  if (lq4 > lp * kMargin) return -1;
  return 0;
}

enum class Near { within, beyond, unsure };

// oracle::within_tolerance(a, b, p) where a bound decides it. With d = b - a, w = p - a (rounded
// as above) the computed cross product d × w is within E = 8ε(|dx·wy| + |dy·wx|) of the exact
// one (four roundings on each product, one on the difference: < 4.01ε, and the computed E is
// itself within a few ε of its value), and the exact distance to the line is |d × w| / |d|.
// T·|d| <= 2^-40·M·|d|·(1 + 2^-600) (the 2^-1060 term is far below 2^-40·M when M >= 2^-401,
// which `modest` differences imply) and its computed value D = 2^-40·M·√(d·d) is within a few ε
// of 2^-40·M·|d|. So |computed cross| > E + 2D puts p farther than T from the line (a fortiori
// from the segment); and when the exact projection of p falls inside [a, b] (computed dot
// product clear of 0 and of |d|² by E' = 8ε(|dx·wx| + |dy·wy|) plus its relative error), the
// distance is the line's, and |computed cross| + E < D / 2 puts it within T.
Near tolerance_filter(const Point& a, const Point& b, const Point& p) {
  if (p == a || p == b) return Near::within;
  const double dx = b.x - a.x, dy = b.y - a.y, wx = p.x - a.x, wy = p.y - a.y;
  if (!(modest(dx) && modest(dy) && modest(wx) && modest(wy))) return Near::unsure;
  const double m = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y),
                             std::abs(p.x), std::abs(p.y)});
  if (m > 0x1p400) return Near::unsure;
  const double cross = std::abs(dx * wy - dy * wx);
  const double e = 8 * kEps * (std::abs(dx * wy) + std::abs(dy * wx));
  const double dd = dx * dx + dy * dy, reach = std::ldexp(m, -40) * std::sqrt(dd);
  if (cross > e + 2 * reach) return Near::beyond;
  const double dot = dx * wx + dy * wy, e_dot = 8 * kEps * (std::abs(dx * wx) + std::abs(dy * wy));
  const bool inside = dot > e_dot && dot + e_dot < dd * (1 - 8 * kEps);
  if (inside && cross + e < reach / 2) return Near::within;
  return Near::unsure;
}

// The rung excuse of the file comment, for one mesh. Input points are named by their first copy
// (InputPoints::rep), so segments that end at duplicates of one point meet there.
class RungExcuse {
 public:
  explicit RungExcuse(const Context& ctx) : ctx_(ctx) {}

  // The apex (a mesh vertex, original number) of a small input angle that the edge (u, v) of a
  // triangle with corner r (local numbers) is a rung across, or kNone.
  uint32_t rung_apex(uint32_t r, uint32_t u, uint32_t v) {
    if (!index_) index_.emplace(ctx_.input, ctx_.points.rep);
    const Point &p = ctx_.lp(u), &q = ctx_.lp(v), &c = ctx_.lp(r);
    const std::vector<uint32_t>& on_p = segments_at(u);
    if (on_p.empty()) return kNone;
    const std::vector<uint32_t>& on_q = segments_at(v);  // unordered_map: on_p stays valid
    for (uint32_t s1 : on_p)
      for (uint32_t s2 : on_q) {
        if (s1 == s2) continue;
        Meeting& meeting = meeting_of(s1, s2);
        for (Apex& apex : meeting.apexes) {
          const Point& a = apex.at;
          // Locality also keeps p and q off a: |ap| = 0 would force |aq| = 0.
          if (!at_most_twice(a, p, q) || !at_most_twice(a, q, p)) continue;
          if (!at_most_twice(a, c, p) && !at_most_twice(a, c, q)) continue;
          if (small_wedge(apex, s1 < s2 ? s1 : s2, s1 < s2 ? s2 : s1, s1 < s2 ? p : q,
                          s1 < s2 ? q : p))
            return apex.vertex;
        }
      }
    return kNone;
  }

  // Whether corner r (local numbers) of a triangle with the other corners u, v is a corner
  // between two input segments (the file comment): (r, u) and (r, v) constraint edges on
  // different segments not on one line.
  bool corner_between_segments(const ConstraintChains& chains, uint32_t r, uint32_t u,
                               uint32_t v) {
    if (!chains.contains(r, u) || !chains.contains(r, v)) return false;
    if (!index_) index_.emplace(ctx_.input, ctx_.points.rep);
    const std::vector<uint32_t>& on_r = segments_at(r);  // unordered_map: references stay valid
    const std::vector<uint32_t>& on_u = segments_at(u);
    const std::vector<uint32_t>& on_v = segments_at(v);
    auto holds = [](const std::vector<uint32_t>& list, uint32_t s) {
      return std::find(list.begin(), list.end(), s) != list.end();
    };
    for (uint32_t s1 : on_r) {
      if (!holds(on_u, s1)) continue;
      for (uint32_t s2 : on_r)
        if (s2 != s1 && holds(on_v, s2) && !one_line(s1, s2)) return true;
    }
    return false;
  }

 private:
  // Where two segments meet: a common end, or a mesh vertex within T of both (their crossing,
  // or an end of one on the other). wedge[2·i + j] caches whether the rays from `at` toward end
  // i of the lower-numbered segment and end j of the other make less than 60° (-1: not yet).
  struct Apex {
    uint32_t vertex;
    Point at;
    std::array<int8_t, 4> wedge{-1, -1, -1, -1};
  };
  struct Meeting {
    std::vector<Apex> apexes;
  };

  // |ap| <= 2|aq|, exactly.
  static bool at_most_twice(const Point& a, const Point& p, const Point& q) {
    const int f = twice_distance_filter(a, p, q);
    return (f != 0 ? f : oracle::compare_twice_distance(a, p, q)) <= 0;
  }

  // A segment's bounding box widened by `reach`, twice tolerance_reach (segment_index.h) of its
  // largest coordinate: it holds every point within T of the segment, as MeshGrid's query
  // along the segment widened by reach holds every such vertex.
  struct Box {
    Point lo, hi;
    double reach;
  };
  Box box_of(uint32_t s) const {
    const Point &a = end(s, 0), &b = end(s, 1);
    const double r =
        2 * tolerance_reach(std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)}));
    return {{std::min(a.x, b.x) - r, std::min(a.y, b.y) - r},
            {std::max(a.x, b.x) + r, std::max(a.y, b.y) + r},
            r};
  }
  static bool inside(const Box& b, const Point& p) {
    return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y;
  }

  const Segment& seg(uint32_t s) const { return ctx_.input.segments[s]; }
  bool one_line(uint32_t s1, uint32_t s2) const {
    return oracle::orient2d(end(s1, 0), end(s1, 1), end(s2, 0)) == 0 &&
           oracle::orient2d(end(s1, 0), end(s1, 1), end(s2, 1)) == 0;
  }
  const Point& end(uint32_t s, int i) const { return ctx_.input.points[seg(s)[i]]; }

  // Every segment within T of local vertex v (cached per mesh vertex). SegmentIndex leaves out
  // segments that name no point or one location twice: those have no side to lie on.
  const std::vector<uint32_t>& segments_at(uint32_t v) {
    auto [it, fresh] = on_.try_emplace(ctx_.vid(v));
    if (!fresh) return it->second;
    const Point& p = ctx_.lp(v);
    for (uint32_t s : index_->near(p))
      if (within_t(s, p)) it->second.push_back(s);
    return it->second;
  }

  // oracle::within_tolerance(ends of s, p), behind tolerance_filter.
  bool within_t(uint32_t s, const Point& p) const {
    const Point &a = end(s, 0), &b = end(s, 1);
    const Near near = tolerance_filter(a, b, p);
    return near == Near::within || (near == Near::unsure && oracle::within_tolerance(a, b, p));
  }

  // Where segments s1 and s2 meet (cached per pair). Two distinct locations make at most one
  // common end, which is then the only apex. Otherwise every used mesh vertex within T of both
  // is a candidate, unless they lie on one line (no wedge): the vertex at their crossing, or an
  // end of one on (or within T of) the other.
  Meeting& meeting_of(uint32_t s1, uint32_t s2) {
    const uint64_t key = uint64_t(std::min(s1, s2)) << 32 | std::max(s1, s2);
    auto [it, fresh] = pairs_.try_emplace(key);
    if (!fresh) return it->second;
    std::vector<Apex>& apexes = it->second.apexes;
    const auto& rep = ctx_.points.rep;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        if (rep[seg(s1)[i]] == rep[seg(s2)[j]]) {
          if (rep[seg(s1)[1 - i]] != rep[seg(s2)[1 - j]]) {
            const uint32_t a = rep[seg(s1)[i]];
            apexes.push_back({a, ctx_.input.points[a]});
          }
          return it->second;
        }
    const Box b1 = box_of(s1), b2 = box_of(s2);
    // Boxes widened by tolerance_reach (segment_index.h) hold every point within T: disjoint
    // ones leave no vertex within T of both.
    if (b1.hi.x < b2.lo.x || b2.hi.x < b1.lo.x || b1.hi.y < b2.lo.y || b2.hi.y < b1.lo.y)
      return it->second;
    if (one_line(s1, s2)) return it->second;
    // Along the shorter (in box size) of the two.
    const uint32_t along = b1.hi.x - b1.lo.x + (b1.hi.y - b1.lo.y) <=
                                   b2.hi.x - b2.lo.x + (b2.hi.y - b2.lo.y)
                               ? s1
                               : s2;
    if (!grid_) grid_.emplace(ctx_.lpoints(), ctx_.ltriangles());
    std::vector<uint32_t> found;  // original numbers: split copies share one
    for (uint32_t v : grid_->vertices_near(end(along, 0), end(along, 1), box_of(along).reach)) {
      const Point& p = ctx_.lp(v);
      if (!inside(b1, p) || !inside(b2, p)) continue;
      if (within_t(s1, p) && within_t(s2, p)) found.push_back(ctx_.vid(v));
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    for (uint32_t v : found) apexes.push_back({v, ctx_.mesh.vertices[v]});
    return it->second;
  }

  // The end of segment s whose ray from the apex holds p: the other end when the apex is one of
  // s's ends, else the one end e with (p - a)·(e - a) > 0 (exact); -1 when neither or both are.
  int ray_end(uint32_t s, const Point& a, const Point& p) const {
    if (end(s, 0) == a) return 1;
    if (end(s, 1) == a) return 0;
    const bool toward0 = oracle::dot_sign(a, p, a, end(s, 0)) > 0,
               toward1 = oracle::dot_sign(a, p, a, end(s, 1)) > 0;
    return toward0 == toward1 ? -1 : (toward0 ? 0 : 1);
  }

  // Whether the rays of s1 (holding p) and s2 (holding q) from the apex make an angle strictly
  // between 0 and 60 degrees (exact): orient2d == 0 is 0° (one ray) or 180°.
  bool small_wedge(Apex& apex, uint32_t s1, uint32_t s2, const Point& p, const Point& q) {
    const int i = ray_end(s1, apex.at, p), j = ray_end(s2, apex.at, q);
    if (i < 0 || j < 0) return false;
    int8_t& known = apex.wedge[2 * i + j];
    if (known < 0) {
      const Point &x1 = end(s1, i), &x2 = end(s2, j);
      known = oracle::orient2d(apex.at, x1, x2) != 0 &&
              sixty_.compare(apex.at, x1, x2) == oracle::AngleBound::Order::below;
    }
    return known == 1;
  }

  const Context& ctx_;
  const oracle::AngleBound sixty_{60};
  std::optional<SegmentIndex> index_;                       // on the first rung test
  std::optional<MeshGrid> grid_;                            // on the first pair with no common end
  std::unordered_map<uint32_t, std::vector<uint32_t>> on_;  // mesh vertex → segments within T
  std::unordered_map<uint64_t, Meeting> pairs_;             // segment pair → where they meet
};

// "vertex 3" or "vertices 3, 17, …": sorted, at most kListed of them named.
std::string vertex_list(const Context& ctx, const std::vector<uint32_t>& vs) {
  constexpr std::size_t kListed = 20;
  std::string list = vs.size() == 1 ? "vertex " : "vertices ";
  for (std::size_t k = 0; k < std::min(vs.size(), kListed); ++k)
    list += (k ? ", " : "") + ctx.num(vs[k]);
  if (vs.size() > kListed) list += ", … (" + std::to_string(vs.size() - kListed) + " more)";
  return list;
}

// "min-angle: N triangles below the bound are excused as rungs across input angles below 60° at
// input vertices 3, 17 (T = …)", or "… as corners between two input segments at …" (`what`);
// vertices (apexes, corners) at crossings (Steiner vertices) are named apart.
std::string excuse_note(const Context& ctx, const std::string& what, std::vector<uint32_t> at) {
  const std::size_t n = at.size();
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  const auto first_crossing =
      std::lower_bound(at.begin(), at.end(), uint32_t(ctx.input.points.size()));
  const std::vector<uint32_t> inputs(at.begin(), first_crossing), crossings(first_crossing, at.end());
  std::string where;
  if (!inputs.empty()) where = "input " + vertex_list(ctx, inputs);
  if (!crossings.empty())
    where += (inputs.empty() ? "" : " and ") + std::string("crossings of segments at ") +
             vertex_list(ctx, crossings);
  return "min-angle: " + std::to_string(n) +
         (n == 1 ? " triangle below the bound is" : " triangles below the bound are") +
         " excused as " + what + " at " + where + " (" + std::string(oracle::kToleranceText) +
         ")";
}

// The input-feature excuse (check.h): mesh vertices u and v (local numbers) are two input
// points at different locations, each within T of the other.
bool input_feature(const Context& ctx, uint32_t u, uint32_t v) {
  const uint32_t a = ctx.vid(u), b = ctx.vid(v);
  const std::size_t n = ctx.input.points.size();
  if (a >= n || b >= n) return false;
  const Point &p = ctx.input.points[a], &q = ctx.input.points[b];
  if (p == q || ctx.lp(u) != p || ctx.lp(v) != q) return false;
  return oracle::within_tolerance(p, p, q);
}

}  // namespace

void check_min_angle(Context& ctx, Violations& out) {
  using Order = oracle::AngleBound::Order;
  const double bound = ctx.expect.min_angle_deg;
  const oracle::AngleBound exact(bound);
  const double bound_rad = bound * std::numbers::pi / 180;
  const bool may_excuse = ctx.pslg && !ctx.input.segments.empty();
  // Constraint edges exist from level manifold on; traced on the first corner that asks.
  const bool may_corner = may_excuse && ctx.level >= Level::manifold;
  const ConstraintChains* chains = nullptr;
  RungExcuse excuse(ctx);
  std::vector<uint32_t> apexes;   // per triangle a rung excuses, its apex (mesh vertex)
  std::vector<uint32_t> corners;  // per triangle excused as a corner, the corner (mesh vertex)
  std::vector<uint32_t> features;  // per triangle facing an input feature below T, an end of it
  const auto& tris = ctx.ltriangles();
  for (uint32_t t = 0; t < tris.size(); ++t) {
    int first = -1;  // the first corner below the bound (or undecided): the one reported
    Order first_order = Order::below;
    uint32_t apex = kNone;
    std::array<int, 3> below{};  // the corners below the bound, for the corner excuse
    int n_below = 0;
    for (int k = 0; k < 3 && apex == kNone; ++k) {
      const Point &a = ctx.lp(tris[t][k]), &b = ctx.lp(tris[t][(k + 1) % 3]),
                  &c = ctx.lp(tris[t][(k + 2) % 3]);
      Filter f = angle_filter(a, b, c, bound_rad);
      if (f == Filter::above) continue;
      const Order order = f == Filter::below ? Order::below : exact.compare(a, b, c);
      if (order == Order::above || order == Order::equal) continue;
      if (first < 0) first = k, first_order = order;
      if (!may_excuse) break;
      below[n_below++] = k;
      apex = excuse.rung_apex(tris[t][k], tris[t][(k + 1) % 3], tris[t][(k + 2) % 3]);
    }
    if (apex != kNone) {
      apexes.push_back(apex);
      continue;
    }
    if (first < 0) continue;
    bool corner = false;
    for (int i = 0; i < n_below && may_corner && !corner; ++i) {
      const int k = below[i];
      if (!chains) chains = &chains_of(ctx);
      corner = excuse.corner_between_segments(*chains, tris[t][k], tris[t][(k + 1) % 3],
                                              tris[t][(k + 2) % 3]);
      if (corner) corners.push_back(ctx.vid(tris[t][k]));
    }
    if (corner) continue;
    bool feature = false;
    for (int i = 0; i < n_below && !feature; ++i) {
      const int k = below[i];
      feature = input_feature(ctx, tris[t][(k + 1) % 3], tris[t][(k + 2) % 3]);
      if (feature) features.push_back(ctx.vid(tris[t][(k + 1) % 3]));
    }
    if (feature) continue;
    const uint32_t v = tris[t][first];
    const Point &a = ctx.lp(v), &b = ctx.lp(tris[t][(first + 1) % 3]),
                &c = ctx.lp(tris[t][(first + 2) % 3]);
    double approx = std::atan2(std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)),
                               (b.x - a.x) * (c.x - a.x) + (b.y - a.y) * (c.y - a.y)) *
                    180 / std::numbers::pi;
    std::string what = first_order == Order::undecided
                           ? " is within 2^-300 (in tangent) of the bound, undecided: "
                           : " is below the bound: ";
    out.add("min-angle", {ctx.tid(t)}, {ctx.vid(v)},
            "the angle of " + ctx.tname(t) + " at vertex " + ctx.vname(v) + what + "about " +
                degrees_text(approx) + " < " + degrees_text(bound) + " degrees");
  }
  if (!apexes.empty())
    ctx.notes.push_back(excuse_note(ctx, "rungs across input angles below 60°", apexes));
  if (!corners.empty())
    ctx.notes.push_back(excuse_note(ctx, "corners between two input segments", corners));
  if (!features.empty())
    ctx.notes.push_back(excuse_note(
        ctx, "facing an edge between two input points within T of each other (a feature of the "
             "input at the scale of rounding)",
        features));
}

void check_max_area(Context& ctx, Violations& out) {
  const double A = ctx.expect.max_area, twice = 2 * A;
  const double err_coeff = (3 + 16 * kEps) * kEps;  // Shewchuk's ccwerrboundA
  const auto& tris = ctx.ltriangles();
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Point &a = ctx.lp(tris[t][0]), &b = ctx.lp(tris[t][1]), &c = ctx.lp(tris[t][2]);
    double left = (a.x - c.x) * (b.y - c.y), right = (a.y - c.y) * (b.x - c.x);
    double det = left - right, err = err_coeff * (std::abs(left) + std::abs(right));
    double mag = std::abs(left) + std::abs(right);
    bool filter_ok = std::isfinite(twice) && mag < 1e300 && (mag == 0 || mag > 1e-280);
    int cmp;
    if (filter_ok && det + err < twice)
      cmp = -1;
    else if (filter_ok && det - err > twice)
      cmp = 1;
    else
      cmp = oracle::compare_twice_area(a, b, c, A);
    if (cmp <= 0) continue;
    out.add("max-area", {ctx.tid(t)}, ctx.vids({tris[t][0], tris[t][1], tris[t][2]}),
            ctx.tname(t) + " has area about " + degrees_text(det / 2) + ", above the bound " +
                degrees_text(A));
  }
}

}  // namespace circumspect::properties::detail
