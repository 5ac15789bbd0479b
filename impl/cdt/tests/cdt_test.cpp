// cdt checked with its own exact checker (written here against predicates::Exact, sharing
// nothing with the algorithm): strictly counter-clockwise triangles, each directed edge once,
// every input segment present as a chain of edges through vertices exactly on it (inputs without
// crossings), every other interior edge locally Delaunay, Euler's formula for the covered region,
// and no triangle in a hole. Then the rules of cdt.h one by one: segments through vertices,
// overlapping and repeated segments, crossings and their Steiner points, --no-steiner, holes and
// the exterior, determinism, and the step budgets reached through a lying kernel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "fuzz/generators.h"
#include "impl/cdt/cdt.h"
#include "impl/cdt/cdt_impl.h"
#include "predicates/kernel.h"

using namespace circumspect;
using predicates::Exact;

namespace {

using EdgeSet = std::set<std::pair<uint32_t, uint32_t>>;

std::pair<uint32_t, uint32_t> undirected(uint32_t a, uint32_t b) {
  return a < b ? std::pair{a, b} : std::pair{b, a};
}

bool on_closed_segment(const Point& a, const Point& b, const Point& p) {
  if (Exact::orient2d(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_cross(const Point& a, const Point& b, const Point& c, const Point& d) {
  return Exact::orient2d(a, b, c) * Exact::orient2d(a, b, d) < 0 &&
         Exact::orient2d(c, d, a) * Exact::orient2d(c, d, b) < 0;
}

// First problem with the mesh as a CDT of `in` (no crossings in `in`), or "".
std::string problems(const Input& in, const Mesh& m, bool expect_hull_kept) {
  const auto& p = m.vertices;
  for (std::size_t i = 0; i < in.points.size(); ++i)
    if (!(p[i] == in.points[i])) return "vertex " + std::to_string(i) + " moved";
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> directed;  // edge -> opposite vertex
  for (const auto& t : m.triangles) {
    if (Exact::orient2d(p[t[0]], p[t[1]], p[t[2]]) <= 0) return "a triangle is not CCW";
    for (int i = 0; i < 3; ++i)
      if (!directed.emplace(std::pair{t[(i + 1) % 3], t[(i + 2) % 3]}, t[i]).second)
        return "a directed edge is used twice";
  }
  // The chains: edges between vertices that are exactly on a segment.
  // The mesh uses the first copy of each location (duplicates merge; -0 equals 0).
  std::vector<uint32_t> first(in.points.size());
  for (uint32_t i = 0; i < in.points.size(); ++i) {
    first[i] = i;
    for (uint32_t j = 0; j < i; ++j)
      if (in.points[j] == in.points[i]) {
        first[i] = j;
        break;
      }
  }
  EdgeSet constrained;
  std::map<uint32_t, std::vector<uint32_t>> adjacent;
  for (const auto& [e, apex] : directed) adjacent[e.first].push_back(e.second);
  for (const auto& s : in.segments) {
    const Point &a = in.points[s[0]], &b = in.points[s[1]];
    if (a == b || m.triangles.empty()) continue;
    // Walk from s[0] by edges to vertices on [a, b], strictly nearer b each step.
    uint32_t v = first[s[0]];
    auto dist = [&](const Point& q) { return std::abs(q.x - b.x) + std::abs(q.y - b.y); };
    for (int guard = 0; !(p[v] == b) && guard < 100000; ++guard) {
      uint32_t next = UINT32_MAX;
      for (uint32_t w : adjacent[v])
        if (on_closed_segment(a, b, p[w]) && dist(p[w]) < dist(p[v])) next = w;
      for (const auto& [e, apex] : directed)  // the reverse direction of boundary edges
        if (e.second == v && on_closed_segment(a, b, p[e.first]) && dist(p[e.first]) < dist(p[v]))
          next = e.first;
      if (next == UINT32_MAX) {
        // Inside a removed region a segment may be absent; the domain test below decides.
        if (!expect_hull_kept) break;
        return "segment (" + std::to_string(s[0]) + ", " + std::to_string(s[1]) + ") is missing";
      }
      constrained.insert(undirected(v, next));
      v = next;
    }
  }
  std::size_t interior_edges = 0, boundary_edges = 0;
  for (const auto& [e, apex] : directed) {
    auto back = directed.find({e.second, e.first});
    if (back == directed.end()) {
      ++boundary_edges;
      continue;
    }
    if (e.first > e.second) continue;
    ++interior_edges;
    if (constrained.count(undirected(e.first, e.second))) continue;
    if (Exact::incircle(p[e.first], p[e.second], p[apex], p[back->second]) > 0)
      return "edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) +
             ") is not locally Delaunay and not constrained";
  }
  if (expect_hull_kept && !m.triangles.empty()) {
    // A triangulated disc: V - E + F = 1.
    std::set<uint32_t> used;
    for (const auto& t : m.triangles) used.insert(t.begin(), t.end());
    const long v = static_cast<long>(used.size());
    const long e = static_cast<long>(interior_edges + boundary_edges);
    if (v - e + static_cast<long>(m.triangles.size()) != 1) return "V - E + F != 1";
  }
  return "";
}

// Random segments between the points, none crossing another or passing through a point.
Input with_random_segments(std::vector<Point> pts, std::size_t tries, uint64_t seed) {
  Input in{std::move(pts), {}, {}};
  std::mt19937_64 rng(seed);
  const auto n = static_cast<uint32_t>(in.points.size());
  for (std::size_t k = 0; k < tries && n >= 2; ++k) {
    const uint32_t i = static_cast<uint32_t>(rng() % n), j = static_cast<uint32_t>(rng() % n);
    const Point &a = in.points[i], &b = in.points[j];
    if (a == b) continue;
    bool ok = true;
    for (const auto& s : in.segments) {
      const Point &c = in.points[s[0]], &d = in.points[s[1]];
      if (segments_cross(a, b, c, d) || (s[0] == i && s[1] == j)) ok = false;
    }
    for (uint32_t q = 0; q < n && ok; ++q)
      if (!(in.points[q] == a) && !(in.points[q] == b) && on_closed_segment(a, b, in.points[q]))
        ok = false;
    if (ok) in.segments.push_back({i, j});
  }
  return in;
}

Options hull_kept() {
  Options o;
  o.keep_convex_hull = true;
  return o;
}

}  // namespace

TEST_CASE("cdt: random segments on every point family are constrained Delaunay",
          "[impl][cdt]") {
  for (const auto& family : fuzz::families()) {
    if (family.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : {8, 40, 150}) {
      Input in = with_random_segments(family.generate(n, 3).points, n / 3, n);
      for (Kernel k : {Kernel::robust, Kernel::exact}) {
        Options o = hull_kept();
        o.kernel = k;
        const Mesh m = impl::cdt(in, o);
        INFO(family.name << " n=" << n << " segments=" << in.segments.size());
        CHECK(problems(in, m, true) == "");
        CHECK(m.vertices.size() == in.points.size());  // no crossing, no Steiner point
      }
    }
  }
}

TEST_CASE("cdt: a segment through vertices and overlapping segments become one chain",
          "[impl][cdt]") {
  // Points 1, 2 lie on segment (0, 3); segment (1, 4) overlaps it; (2, 2) is zero-length.
  Input in{{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {0, 4}, {4, 0}},
           {{0, 3}, {1, 4}, {2, 2}, {3, 0}},
           {}};
  std::vector<std::string> warnings;
  Options o = hull_kept();
  o.warn = [&](const std::string& w) { warnings.push_back(w); };
  impl::CdtStats stats;
  const Mesh m = impl::cdt(in, o, &stats);
  CHECK(problems(in, m, true) == "");
  CHECK(stats.dropped == 2);  // the zero-length one and (3, 0), a repeat of (0, 3)
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].find("zero-length") != std::string::npos);
  CHECK(warnings[1].find("repeat") != std::string::npos);
  // Every piece of the diagonal is listed once: (0,1) (1,2) (2,3) (3,4).
  EdgeSet listed;
  for (const auto& s : m.segments) listed.insert(undirected(s[0], s[1]));
  CHECK(listed == EdgeSet{{0, 1}, {1, 2}, {2, 3}, {3, 4}});
}

TEST_CASE("cdt: crossing segments meet at the rounded intersection", "[impl][cdt]") {
  // Two diagonals of a slightly skewed square: the crossing is not representable.
  Input in{{{0, 0}, {4, 0}, {4, 4}, {0, 4.1}}, {{0, 2}, {1, 3}}, {}};
  std::vector<std::string> warnings;
  Options o = hull_kept();
  o.warn = [&](const std::string& w) { warnings.push_back(w); };
  impl::CdtStats stats;
  const Mesh m = impl::cdt(in, o, &stats);
  REQUIRE(m.vertices.size() == 5);
  CHECK(stats.steiner == 1);
  CHECK(stats.induced == 0);
  CHECK(warnings.empty());
  const Point s = m.vertices[4];
  CHECK(s == predicates::Robust::intersection(in.points[0], in.points[2], in.points[1],
                                              in.points[3]));
  // The four pieces are the mesh's segments and edges; four triangles around the Steiner point.
  EdgeSet listed;
  for (const auto& e : m.segments) listed.insert(undirected(e[0], e[1]));
  CHECK(listed.count({0, 4}) == 1);
  CHECK(listed.count({2, 4}) == 1);
  CHECK(listed.count({1, 4}) == 1);
  CHECK(listed.count({3, 4}) == 1);
  CHECK(m.triangles.size() == 4);
  for (const auto& t : m.triangles) CHECK(Exact::orient2d(m.vertices[t[0]], m.vertices[t[1]],
                                                          m.vertices[t[2]]) > 0);

  SECTION("an exactly representable crossing lands on its point; three segments through it") {
    Input star{{{-2, 0}, {2, 0}, {0, -2}, {0, 2}, {-2, -2}, {2, 2}}, {{0, 1}, {2, 3}, {4, 5}}, {}};
    impl::CdtStats st;
    const Mesh sm = impl::cdt(star, hull_kept(), &st);
    CHECK(st.steiner == 1);  // (0, 0), shared by all three
    REQUIRE(sm.vertices.size() == 7);
    CHECK(sm.vertices[6] == Point{0, 0});
    CHECK(sm.segments.size() == 6);  // each of the three split at the centre
  }

  SECTION("a crossing an ulp of the larger coordinate from an end snaps to it") {
    // From pslg-near-crossing (100 points, seed 2): the second segment ends 2 ulps past the
    // first, which it crosses 10^-15 from that end: 1 ulp of y ≈ 11.2, but 6 ulps of x ≈ 1.19.
    // Counted in each coordinate's own ulps it was a Steiner point beside the end, and refine
    // left 10^-5 degree triangles on that edge.
    Input near{{{0.856482554761356, 10.883774413528139},
                {2.5572948781417555, 12.57062378979775},
                {0.9750805863923253, 11.423125478470013},
                {1.1859367584260267, 11.210523938047459}},
               {{0, 1}, {2, 3}},
               {}};
    REQUIRE(segments_cross(near.points[0], near.points[1], near.points[2], near.points[3]));
    for (Kernel k : {Kernel::robust, Kernel::exact}) {
      std::vector<std::string> said;
      Options no = hull_kept();
      no.kernel = k;
      no.warn = [&](const std::string& w) { said.push_back(w); };
      impl::CdtStats st;
      const Mesh nm = impl::cdt(near, no, &st);
      CHECK(st.steiner == 0);
      CHECK(st.snapped == 1);
      CHECK(nm.vertices.size() == 4);
      REQUIRE(said.size() == 1);
      CHECK_THAT(said[0], Catch::Contains("cross within 1 ulps of vertex 3"));
      // The first segment bends through the end: its pieces and the second segment are listed.
      EdgeSet pieces;
      for (const auto& e : nm.segments) pieces.insert(undirected(e[0], e[1]));
      CHECK(pieces == EdgeSet{{0, 3}, {1, 3}, {2, 3}});
    }
  }
}

TEST_CASE("cdt: two segments cross once, and a later crossing of their bent pieces snaps",
          "[impl][cdt]") {
  // Shrunk from corpus/fuzz_cdt/fuzz-54ca95458350ef7a.poly: segments from near the origin
  // (subnormal coordinates) to y ≈ -5.5e303, x ≈ 6e-275, nearly parallel, so that along the
  // stretch where they cross their x differ by less than a subnormal ulp. Every rounded crossing
  // bends the pieces across each other again; each such repeat made a new Steiner point, in a
  // column 2041 ulps a step, until the Steiner budget threw (741 points for the fuzzer's input).
  Input in{{{0, 0x0.0c01fp-1022},
            {0x0.000401p-1022, 0x0.0003ffp-1022},
            {0x0.0003ffp-1022, 0x0.0004008p-1022},
            {0x0.0004p-1022, 0x0.100003fffp-1022},
            {0x1.00600050004p-911, -0x1.00000d3p+1009},
            {0x1.005802500003fp-911, -0x1.fffdffc008p+1008},
            {0x1.8p+1009, -0x1p+1008},
            {-0x0.000401p-1022, 0x0.17ffe1p-1022},
            {0x1.00600050004p-910, -0x1p+1009}},
           {{5, 3}, {2, 4}, {0, 4}, {2, 6}, {1, 7}, {7, 8}},
           {}};
  std::size_t crossing_pairs = 0;
  for (std::size_t i = 0; i < in.segments.size(); ++i)
    for (std::size_t j = i + 1; j < in.segments.size(); ++j)
      crossing_pairs += segments_cross(in.points[in.segments[i][0]], in.points[in.segments[i][1]],
                                       in.points[in.segments[j][0]], in.points[in.segments[j][1]]);
  REQUIRE(crossing_pairs == 8);
  for (Kernel k : {Kernel::robust, Kernel::exact}) {
    std::vector<std::string> warnings;
    Options o;
    o.kernel = k;
    o.warn = [&](const std::string& w) { warnings.push_back(w); };
    impl::CdtStats stats;
    Mesh m;
    REQUIRE_NOTHROW(m = impl::cdt(in, o, &stats));
    // At most one Steiner point per pair of crossing segments; the repeats snap to an end.
    CHECK(stats.steiner <= crossing_pairs);
    CHECK(m.vertices.size() == in.points.size() + stats.steiner);
    CHECK(std::count_if(warnings.begin(), warnings.end(), [](const std::string& w) {
            return w.find("crosses the other again") != std::string::npos;
          }) >= 1);
    std::set<std::pair<uint32_t, uint32_t>> directed;
    for (const auto& t : m.triangles) {
      CHECK(Exact::orient2d(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]) > 0);
      for (int i = 0; i < 3; ++i) CHECK(directed.insert({t[i], t[(i + 1) % 3]}).second);
    }
    CHECK_FALSE(m.triangles.empty());
  }
}

TEST_CASE("cdt: a segment crossing two collinear segments at their common point makes one vertex",
          "[impl][cdt]") {
  // Shrunk from corpus/fuzz_refine/fuzz-collinear-crossing-5664635f8b17.poly. Segments 0 and 3
  // are collinear and overlap; segments 1 and 2 each cross both, at one exact point per line,
  // and cross each other. Segment 1 crosses segment 2 first, so segment 2's pieces are bent,
  // and its two crossings with the collinear pair, rounded from different pieces, fell 5 ulps
  // apart (one more than the snap distance): two Steiner points 1.8e-14 apart, around which the
  // refiner's shells cascaded into hundreds of vertices.
  Input in{{{58.19300856437896, -32.71749211936677},
            {66, 2},
            {32, 96},
            {32, 32},
            {83.53919422201713, 22.50971921779299},
            {55.621728023239385, 80.44340261837992},
            {56.90736829380917, 23.862955249506577},
            {53.05044748209981, 193.6042973561266}},
           {{0, 5}, {3, 4}, {1, 2}, {6, 7}},
           {}};
  REQUIRE(Exact::orient2d(in.points[0], in.points[5], in.points[6]) == 0);
  REQUIRE(Exact::orient2d(in.points[0], in.points[5], in.points[7]) == 0);
  for (Kernel k : {Kernel::robust, Kernel::exact}) {
    std::vector<std::string> warnings;
    Options o = hull_kept();
    o.kernel = k;
    o.warn = [&](const std::string& w) { warnings.push_back(w); };
    impl::CdtStats stats;
    const Mesh m = impl::cdt(in, o, &stats);
    // Three Steiner points: 1 x 2, and 1 and 2 each x the collinear pair (one point each).
    CHECK(stats.steiner == 3);
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      for (std::size_t j = i + 1; j < m.vertices.size(); ++j) {
        const Point &p = m.vertices[i], &q = m.vertices[j];
        INFO("vertices " << i << " and " << j);
        CHECK(std::max(std::abs(p.x - q.x), std::abs(p.y - q.y)) > 1e-9);
      }
    CHECK(std::count_if(warnings.begin(), warnings.end(), [](const std::string& w) {
            return w.find("on the same line as one of them") != std::string::npos;
          }) == 2);
  }
}

TEST_CASE("cdt: --no-steiner rejects a crossing and names both segments", "[impl][cdt]") {
  Input in{{{0, 0}, {4, 0}, {4, 4}, {0, 4.1}}, {{0, 2}, {1, 3}}, {}};
  Options o;
  o.allow_steiner = false;
  try {
    impl::cdt(in, o);
    FAIL("no error for crossing segments");
  } catch (const InputError& e) {
    const std::string why = e.reason();
    CHECK(why.find("segment 1") != std::string::npos);
    CHECK(why.find("segment 0") != std::string::npos);
    CHECK(why.find("--no-steiner") != std::string::npos);
  }
}

TEST_CASE("cdt: holes and the exterior are eaten", "[impl][cdt]") {
  // A square with a square hole, and a notch cut into the outer boundary (concave domain).
  Input in{{{0, 0}, {10, 0}, {10, 10}, {5, 6}, {0, 10},  // outer, concave at (5, 6)
            {3, 2}, {7, 2}, {7, 4}, {3, 4}},              // the hole
           {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}, {5, 6}, {6, 7}, {7, 8}, {8, 5}},
           {{5, 3}}};
  auto covered = [&](const Mesh& m, const Point& q) {
    for (const auto& t : m.triangles) {
      const Point &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      if (Exact::orient2d(a, b, q) > 0 && Exact::orient2d(b, c, q) > 0 &&
          Exact::orient2d(c, a, q) > 0)
        return true;
    }
    return false;
  };
  const Mesh carved = impl::cdt(in, Options{});
  CHECK(problems(in, carved, false) == "");
  CHECK_FALSE(covered(carved, {5, 3}));   // in the hole
  CHECK_FALSE(covered(carved, {5, 9}));   // in the notch, outside the domain
  CHECK(covered(carved, {1, 1}));
  CHECK(covered(carved, {5, 5}));         // between the hole and the notch
  const Mesh kept = impl::cdt(in, hull_kept());
  CHECK_FALSE(covered(kept, {5, 3}));
  CHECK(covered(kept, {5, 9}));
  // No segments: the hull is kept whatever the option says, and a seed still eats.
  Input points_only{in.points, {}, {{5, 3}}};
  CHECK(impl::cdt(Input{in.points, {}, {}}, Options{}).triangles.size() == 2 * 9 - 4 - 2);
  // With no segment to stop it, a seed eats everything.
  CHECK(impl::cdt(points_only, Options{}).triangles.empty());
  // A seed outside the hull eats nothing.
  Input outside{in.points, in.segments, {{50, 50}}};
  CHECK(impl::cdt(outside, hull_kept()).triangles.size() ==
        impl::cdt(Input{in.points, in.segments, {}}, hull_kept()).triangles.size());
}

TEST_CASE("cdt: degenerate point sets", "[impl][cdt]") {
  CHECK(impl::cdt(Input{}, Options{}).triangles.empty());
  // Collinear points with a segment: no triangles and no segments.
  Input line{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {{0, 3}}, {}};
  const Mesh m = impl::cdt(line, Options{});
  CHECK(m.triangles.empty());
  CHECK(m.segments.empty());
  CHECK(m.vertices.size() == 4);
  // Duplicates: the mesh uses the first copy, and a segment between copies is zero-length.
  Input dup{{{0, 0}, {1, 0}, {0, 1}, {1, 0}, {1, 1}}, {{1, 3}, {3, 4}}, {}};
  const Mesh d = impl::cdt(dup, hull_kept());
  for (const auto& t : d.triangles) CHECK(std::find(t.begin(), t.end(), 3u) == t.end());
  CHECK(problems(dup, d, true) == "");
}

// Counts, not times (the machines are shared): a curve order alone made the parabola cost
// about n/2 flips per point (quadratic, 81 s at 10^5 points) and mixed magnitudes 53 flips and
// 160 walk steps per point (20 s, the campaign's time-out); an ulp grid beside far points fell
// into one curve cell, 250 steps per point. The BRIO keeps flips near 3 per point everywhere.
// The walk on mixed magnitudes still grows with n (points hug the axes, and a kd-median order
// cannot follow a nearly one-dimensional chain at every scale): 48 steps per point at 2000
// points, 157 at 20000, so that family has its own bound.
TEST_CASE("cdt: the insertion order keeps flips and walks short on every point family",
          "[impl][cdt]") {
  for (const auto& family : fuzz::families()) {
    if (family.pslg) continue;
    Input in{family.generate(20000, 1).points, {}, {}};
    impl::CdtStats stats;
    impl::cdt(in, Options{}, &stats);
    const double n = static_cast<double>(stats.points);
    INFO(family.name << ": " << stats.points << " points, " << stats.point_flips << " flips, "
                     << stats.locate_steps << " walk steps");
    CHECK(static_cast<double>(stats.point_flips) <= 4 * n);
    const double steps = family.name == "mixed-magnitudes" ? 200 : 25;
    CHECK(static_cast<double>(stats.locate_steps) <= steps * n);
  }
}

TEST_CASE("cdt: deterministic", "[impl][cdt]") {
  Input in = with_random_segments(fuzz::find_family("uniform")->generate(300, 9).points, 100, 4);
  const Mesh a = impl::cdt(in, Options{}), b = impl::cdt(in, Options{});
  CHECK(a.triangles == b.triangles);
  CHECK(a.segments == b.segments);
}

namespace {

// Claims every point is inside every circle: Lawson would flip forever.
struct AlwaysFlip {
  static int orient2d(const Point& a, const Point& b, const Point& c) {
    return Exact::orient2d(a, b, c);
  }
  static int incircle(const Point&, const Point&, const Point&, const Point&) { return 1; }
  static Point intersection(const Point& a, const Point& b, const Point& c, const Point& d) {
    return Exact::intersection(a, b, c, d);
  }
};

}  // namespace

TEST_CASE("cdt: a step budget ends a flip loop that cannot end", "[impl][cdt]") {
  Input in{fuzz::find_family("uniform")->generate(50, 1).points, {}, {}};
  impl::CdtStats stats;
  Options o;
  CHECK_THROWS_AS(impl::cdt_detail::Builder<AlwaysFlip>(in, o, stats).run(), std::runtime_error);
}
