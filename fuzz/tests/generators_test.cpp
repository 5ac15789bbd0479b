// The families must be what they claim: deterministic, of the requested size, finite, and
// degenerate in exactly the way their names promise (checked with the exact oracle).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "fuzz/decode.h"
#include "fuzz/generators.h"
#include "oracle/exact.h"

using namespace circumspect;

namespace {

Input make(const char* family, std::size_t n, uint64_t seed = 1) {
  const fuzz::Family* f = fuzz::find_family(family);
  REQUIRE(f != nullptr);
  return f->generate(n, seed);
}

}  // namespace

TEST_CASE("every family is deterministic, sized and finite", "[fuzz][generators]") {
  REQUIRE(fuzz::families().size() >= 14);
  for (const auto& family : fuzz::families()) {
    INFO(family.name);
    for (std::size_t n : {0, 1, 3, 10, 257}) {
      Input a = family.generate(n, 7), b = family.generate(n, 7);
      CHECK(a.points.size() <= n);
      if (family.name != "lattice-circle" && family.name != "nested-circles") CHECK(a.points.size() == n);
      CHECK(a.points == b.points);
      for (const Point& p : a.points) CHECK((std::isfinite(p.x) && std::isfinite(p.y)));
    }
    if (family.name != "convex")  // convex position is one fixed set, only shuffled
      CHECK(family.generate(50, 1).points != family.generate(50, 2).points);
  }
  CHECK(fuzz::find_family("no-such-family") == nullptr);
}

TEST_CASE("cocircular families are exactly cocircular", "[fuzz][generators]") {
  Input circle = make("lattice-circle", 400);
  CHECK(circle.points.size() == 324);  // r = 5·13·17·29 has 324 lattice points on its circle
  const auto& p = circle.points;
  for (std::size_t i = 3; i < p.size(); ++i) REQUIRE(oracle::incircle(p[0], p[1], p[2], p[i]) == 0);

  Input rects = make("rectangles", 40);
  for (std::size_t i = 0; i + 4 <= rects.points.size(); i += 4) {
    const auto* r = &rects.points[i];
    REQUIRE(oracle::incircle(r[0], r[1], r[2], r[3]) == 0);
  }
}

TEST_CASE("collinear families are exactly collinear", "[fuzz][generators]") {
  Input line = make("collinear", 200);
  const auto& p = line.points;
  std::size_t i = 1;
  while (p[i] == p[0]) ++i;
  for (std::size_t k = 0; k < p.size(); ++k) REQUIRE(oracle::orient2d(p[0], p[i], p[k]) == 0);

  Input hull = make("collinear-hull", 400);
  std::size_t on_side = 0;
  for (const Point& q : hull.points) on_side += (q.x == 0 || q.y == 0 || q.x == 1024 || q.y == 1024);
  CHECK(on_side >= 180);
}

TEST_CASE("near-degenerate and scaled families sit where they claim", "[fuzz][generators]") {
  Input k = make("kettner", 100);
  std::size_t near_half = 0;
  for (const Point& q : k.points) near_half += std::fabs(q.x - 0.5) < 1e-14;
  CHECK(near_half >= 90);

  for (const Point& q : make("tiny", 50).points) CHECK(std::fabs(q.x) < 0x1p-1022);  // subnormal
  double largest = 0;
  for (const Point& q : make("huge", 50).points) largest = std::max({largest, std::fabs(q.x), std::fabs(q.y)});
  CHECK(largest > 1e300);

  Input dup = make("grid-duplicates", 90);
  std::set<std::pair<double, double>> distinct;
  for (const Point& q : dup.points) distinct.insert({q.x, q.y});
  CHECK(distinct.size() < dup.points.size());
}

TEST_CASE("decode_points: any bytes give finite points; '#' text is a .node", "[fuzz][decode]") {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 3000; ++i) {
    std::vector<uint8_t> bytes(rng() % 200);
    for (auto& b : bytes) b = uint8_t(rng());
    auto points = fuzz::decode_points(bytes.data(), bytes.size(), 16);
    REQUIRE(points.size() <= 16);
    for (const Point& q : points) REQUIRE((std::isfinite(q.x) && std::isfinite(q.y)));
  }
  std::string text = "# two points\n2 2 0 0\n1 0x1p-1074 0\n2 -0.5 3\n";
  auto points = fuzz::decode_points(reinterpret_cast<const uint8_t*>(text.data()), text.size(), 16);
  REQUIRE(points.size() == 2);
  CHECK(points[0].x == 0x1p-1074);
  CHECK(points[1] == Point{-0.5, 3});
  std::string broken = "# not a node file\nxyz\n";
  CHECK(fuzz::decode_points(reinterpret_cast<const uint8_t*>(broken.data()), broken.size(), 16).empty());
}

// --- PSLG families ------------------------------------------------------------------------
// Checked here with code of their own: brute force over pairs, every sign from the oracle.
namespace {

bool within_box(const Point& a, const Point& b, const Point& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// p strictly inside segment ab (not an endpoint), exactly.
bool inside_segment(const Point& a, const Point& b, const Point& p) {
  return p != a && p != b && within_box(a, b, p) && oracle::orient2d(a, b, p) == 0;
}

bool properly_cross(const Point& a, const Point& b, const Point& c, const Point& d) {
  return oracle::orient2d(a, b, c) * oracle::orient2d(a, b, d) < 0 &&
         oracle::orient2d(c, d, a) * oracle::orient2d(c, d, b) < 0;
}

using Pair = std::pair<Point, Point>;
std::vector<Pair> segments_of(const Input& in) {
  std::vector<Pair> out;
  for (const Segment& s : in.segments) out.push_back({in.points[s[0]], in.points[s[1]]});
  return out;
}

std::size_t proper_crossings(const Input& in) {
  auto s = segments_of(in);
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      count += properly_cross(s[i].first, s[i].second, s[j].first, s[j].second);
  return count;
}

// Pairs of segments that share a point other than a common endpoint, or a point of the input
// inside a segment: what a clean PSLG has none of.
std::size_t contacts(const Input& in) {
  auto s = segments_of(in);
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& [a, b] = s[i];
    for (const Point& p : in.points) count += inside_segment(a, b, p);
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const auto& [c, d] = s[j];
      bool same = (a == c && b == d) || (a == d && b == c);
      count += same || properly_cross(a, b, c, d);
    }
  }
  return count;  // an endpoint inside another segment is counted by the point loop
}

std::size_t points_inside_segments(const Input& in) {
  std::size_t count = 0;
  for (const auto& [a, b] : segments_of(in))
    for (const Point& p : in.points) count += inside_segment(a, b, p);
  return count;
}

// How many segments the ray from p to +x crosses (half-open in y, exact): the parity of
// boundaries around p.
std::size_t ray_crossings(const Input& in, const Point& p) {
  std::size_t count = 0;
  for (auto [a, b] : segments_of(in)) {
    if ((a.y > p.y) == (b.y > p.y)) continue;
    if (a.y > b.y) std::swap(a, b);
    count += oracle::orient2d(a, b, p) > 0;  // p left of the upward edge: the ray crosses it
  }
  return count;
}

const char* const kCleanFamilies[] = {"pslg-random-segments", "pslg-points-segments",
                                      "pslg-polygon-holes", "pslg-crack", "pslg-star-polygon"};

}  // namespace

TEST_CASE("PSLG families: marked, valid indices, hole seeds on nothing", "[fuzz][generators]") {
  std::size_t pslg = 0;
  for (const auto& family : fuzz::families()) {
    INFO(family.name);
    CHECK(family.pslg == (family.name.rfind("pslg-", 0) == 0));
    if (!family.pslg) {
      CHECK(family.generate(50, 1).segments.empty());
      continue;
    }
    ++pslg;
    for (std::size_t n : {0, 1, 2, 3, 4, 7, 12, 31, 100, 1000}) {
      for (uint64_t seed : {1, 2}) {
        Input in = family.generate(n, seed);
        INFO("n = " << n << ", seed " << seed);
        REQUIRE(in.points.size() == n);
        for (const Segment& s : in.segments) REQUIRE((s[0] < n && s[1] < n));
        if (n >= 12) CHECK_FALSE(in.segments.empty());
        for (const Point& h : in.holes) {
          CHECK((std::isfinite(h.x) && std::isfinite(h.y)));
          CHECK(std::find(in.points.begin(), in.points.end(), h) == in.points.end());
          for (const auto& [a, b] : segments_of(in)) CHECK_FALSE((within_box(a, b, h) && oracle::orient2d(a, b, h) == 0));
        }
        Input again = family.generate(n, seed);
        CHECK(again.points == in.points);
        CHECK(again.segments == in.segments);
        CHECK(again.holes == in.holes);
      }
    }
    CHECK(family.generate(100, 1).segments != family.generate(100, 2).segments);
  }
  CHECK(pslg >= 11);
}

TEST_CASE("PSLG families: the clean ones meet only at shared endpoints", "[fuzz][generators]") {
  for (const char* name : kCleanFamilies)
    for (std::size_t n : {10, 100, 1000}) {
      Input in = make(name, n, 3);
      INFO(name << " n = " << n);
      CHECK(contacts(in) == 0);
    }
  // The matching is a matching: no point is the end of two segments.
  Input matched = make("pslg-random-segments", 1000, 4);
  std::vector<int> degree(matched.points.size(), 0);
  for (const Segment& s : matched.segments) CHECK(++degree[s[0]] + ++degree[s[1]] == 2);
  CHECK(matched.segments.size() > 100);
}

TEST_CASE("PSLG families: crossings, points on segments, overlaps where claimed",
          "[fuzz][generators]") {
  for (std::size_t n : {8, 40, 400}) {
    INFO("n = " << n);
    CHECK(proper_crossings(make("pslg-crossing-stars", n, 5)) > 0);
    CHECK(points_inside_segments(make("pslg-through-vertices", n, 5)) > 0);
    if (n >= 40) CHECK(points_inside_segments(make("pslg-grid-segments", n, 5)) > 0);
    CHECK(points_inside_segments(make("pslg-collinear-overlap", n, 5)) > 0);
    // The lattice families cross only at input vertices: no Steiner point is needed.
    CHECK(proper_crossings(make("pslg-through-vertices", n, 5)) == 0);
    CHECK(proper_crossings(make("pslg-collinear-overlap", n, 5)) == 0);
  }
  Input grid = make("pslg-grid-segments", 400, 5);
  for (const auto& [a, b] : segments_of(grid)) CHECK((a.x == b.x || a.y == b.y));
  for (const auto& [a, b] : segments_of(grid))
    for (const auto& [c, d] : segments_of(grid))
      if (properly_cross(a, b, c, d)) {
        // Axis-parallel lattice segments cross at a lattice point, which is one of the points.
        Point at = a.x == b.x ? Point{a.x, c.y} : Point{c.x, a.y};
        CHECK(std::find(grid.points.begin(), grid.points.end(), at) != grid.points.end());
      }
  // Collinear overlap: two segments on one line sharing more than a point.
  Input overlap = make("pslg-collinear-overlap", 200, 6);
  std::size_t overlapping = 0;
  auto s = segments_of(overlap);
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      auto [a, b] = s[i];
      auto [c, d] = s[j];
      if (a == b || c == d || oracle::orient2d(a, b, c) != 0 || oracle::orient2d(a, b, d) != 0) continue;
      overlapping += inside_segment(a, b, c) || inside_segment(a, b, d) || inside_segment(c, d, a) ||
                     (a == c && b == d) || (a == d && b == c);
    }
  CHECK(overlapping > 0);
}

TEST_CASE("PSLG families: near-crossings on both sides, shallow bundles", "[fuzz][generators]") {
  // An end within 1e-12 of another segment, strictly on either side, decided exactly.
  Input near = make("pslg-near-crossing", 300, 7);
  std::size_t left = 0, right = 0;
  for (const auto& [a, b] : segments_of(near))
    for (const Segment& t : near.segments)
      for (uint32_t e : t) {
        const Point& p = near.points[e];
        double len = std::hypot(b.x - a.x, b.y - a.y);
        double distance = std::fabs((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / len;
        if (len == 0 || distance > 1e-12 || !within_box(a, b, p) || p == a || p == b) continue;
        int side = oracle::orient2d(a, b, p);
        left += side > 0;
        right += side < 0;
      }
  CHECK(left > 0);
  CHECK(right > 0);
  CHECK(proper_crossings(near) > 0);  // the ends past the segment cross it

  Input bundle = make("pslg-nearly-parallel", 300, 7);
  CHECK(proper_crossings(bundle) > 0);
  std::size_t shallow = 0;
  for (const auto& [a, b] : segments_of(bundle))
    for (const auto& [c, d] : segments_of(bundle)) {
      double cross = (b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x);
      double norms = std::hypot(b.x - a.x, b.y - a.y) * std::hypot(d.x - c.x, d.y - c.y);
      shallow += properly_cross(a, b, c, d) && std::fabs(cross) < 1e-12 * norms;
    }
  CHECK(shallow > 0);
}

TEST_CASE("PSLG families: holes inside their polygons; a simple star polygon", "[fuzz][generators]") {
  for (std::size_t n : {7, 16, 100, 1000}) {
    Input in = make("pslg-polygon-holes", n, 8);
    INFO("n = " << n);
    REQUIRE_FALSE(in.holes.empty());
    // The outer boundary is the square around every point (an axis-parallel box: exact
    // comparisons). Inside it, an even number of boundary crossings to the right means inside
    // a hole, an odd number in the domain.
    double side = 0;
    for (const Point& p : in.points) side = std::max({side, p.x, p.y});
    auto in_square = [&](const Point& p) { return 0 < p.x && p.x < side && 0 < p.y && p.y < side; };
    for (const Point& h : in.holes) {
      CHECK(in_square(h));
      CHECK(ray_crossings(in, h) % 2 == 0);
    }
    // Every other point is in the domain, or on a boundary.
    for (const Point& p : in.points) {
      bool on_boundary = false;
      for (const auto& [a, b] : segments_of(in)) on_boundary = on_boundary || p == a || p == b;
      if (!on_boundary) CHECK(ray_crossings(in, p) % 2 == 1);
    }
  }
  for (std::size_t n : {3, 4, 10, 1000}) {
    Input star = make("pslg-star-polygon", n, 9);
    INFO("n = " << n);
    REQUIRE(star.segments.size() == n);
    std::vector<int> degree(n, 0);
    for (const Segment& s : star.segments) ++degree[s[0]], ++degree[s[1]];
    CHECK(std::all_of(degree.begin(), degree.end(), [](int d) { return d == 2; }));
    CHECK(contacts(star) == 0);
    CHECK(ray_crossings(star, {0, 0}) == 1);  // the centre is inside
  }
}

TEST_CASE("PSLG families: the benchmark's sizes generate, with their segment counts",
          "[fuzz][generators]") {
  Input points = make("pslg-points-segments", 100000, 1);
  CHECK(points.points.size() == 100000);
  CHECK(points.segments.size() >= 9000);
  CHECK(points.segments.size() <= 10000);
  Input star = make("pslg-star-polygon", 100000, 1);
  CHECK(star.segments.size() == 100000);
}

// --- PSLG families for refinement: small angles, slivers, tiny features --------------------
// Angles are measured in doubles (the families promise them up to rounding); contacts, points
// on lines and loops are exact.
namespace {

constexpr double kSlack = 1e-9;  // degrees: far above rounding, far below any promised margin

// The angle at v between the directions to p and q, in degrees.
double angle_deg(const Point& v, const Point& p, const Point& q) {
  double ux = p.x - v.x, uy = p.y - v.y, wx = q.x - v.x, wy = q.y - v.y;
  return std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy) * 180 / M_PI;
}

// Per point, the other ends of its segments.
std::vector<std::vector<uint32_t>> neighbours(const Input& in) {
  std::vector<std::vector<uint32_t>> out(in.points.size());
  for (const Segment& s : in.segments) {
    out[s[0]].push_back(s[1]);
    out[s[1]].push_back(s[0]);
  }
  return out;
}

// Whether the segments form one loop through every point: each point of degree 2, and walking
// from point 0 returns to it after visiting all.
bool one_loop(const Input& in) {
  auto next = neighbours(in);
  if (in.points.empty() || in.segments.size() != in.points.size()) return false;
  for (const auto& list : next)
    if (list.size() != 2) return false;
  uint32_t previous = 0, at = next[0][0];
  std::size_t steps = 1;
  while (at != 0 && steps <= in.points.size()) {
    uint32_t go = next[at][0] == previous ? next[at][1] : next[at][0];
    previous = at, at = go, ++steps;
  }
  return at == 0 && steps == in.points.size();
}

// Around point v, the angles between its segments taken in angular order, without the largest
// gap (for a fan apex: the gaps between consecutive arms).
std::vector<double> inner_gaps(const Input& in, uint32_t v, const std::vector<uint32_t>& ends) {
  std::vector<double> dir;
  for (uint32_t e : ends)
    dir.push_back(std::atan2(in.points[e].y - in.points[v].y, in.points[e].x - in.points[v].x) *
                  180 / M_PI);
  std::sort(dir.begin(), dir.end());
  std::vector<double> gaps;
  for (std::size_t k = 0; k < dir.size(); ++k)
    gaps.push_back(k + 1 < dir.size() ? dir[k + 1] - dir[k] : dir[0] + 360 - dir[k]);
  gaps.erase(std::max_element(gaps.begin(), gaps.end()));
  return gaps;
}

}  // namespace

TEST_CASE("PSLG families for refinement: closed fans with small angles only at the apex",
          "[fuzz][generators]") {
  double smallest = 360, largest = 0;
  for (std::size_t n : {3, 4, 5, 7, 12, 31, 100, 1000})
    for (uint64_t seed : {1, 2, 3}) {
      Input in = make("pslg-sharp-fans", n, seed);
      INFO("n = " << n << ", seed " << seed);
      CHECK(contacts(in) == 0);
      auto ends = neighbours(in);
      std::size_t apexes = 0, arms = 0, alone = 0;
      for (uint32_t v = 0; v < n; ++v) {
        if (ends[v].empty()) ++alone;
        if (ends[v].size() < 2) continue;
        double least = 180;
        for (std::size_t i = 0; i < ends[v].size(); ++i)
          for (std::size_t j = i + 1; j < ends[v].size(); ++j)
            least = std::min(least, angle_deg(in.points[v], in.points[ends[v][i]], in.points[ends[v][j]]));
        if (least >= 60) {
          CHECK(least >= 65 - kSlack);  // a rim vertex: the base angles of isosceles triangles
          CHECK(ends[v].size() <= 3);
          continue;
        }
        ++apexes;
        arms += ends[v].size();
        CHECK(ends[v].size() <= 6);
        for (double gap : inner_gaps(in, v, ends[v])) {
          CHECK(gap >= 1 - kSlack);
          CHECK(gap <= 50 + kSlack);
          smallest = std::min(smallest, gap), largest = std::max(largest, gap);
        }
      }
      CHECK(apexes >= 1);
      CHECK(alone <= 2);
      CHECK(n == apexes + arms + alone);                  // a fan of k arms: k + 1 points
      CHECK(in.segments.size() == 2 * arms - apexes);     // k arms and k − 1 rim segments
    }
  CHECK(smallest < 3);  // the draws cover [1°, 50°]
  CHECK(largest > 45);
}

TEST_CASE("PSLG families for refinement: a simple polygon with 1-3 sharp spikes",
          "[fuzz][generators]") {
  for (std::size_t n : {3, 4, 5, 6, 9, 40, 1000})
    for (uint64_t seed : {1, 2, 3, 4}) {
      Input in = make("pslg-spiky-polygon", n, seed);
      INFO("n = " << n << ", seed " << seed);
      REQUIRE(one_loop(in));
      CHECK(contacts(in) == 0);
      CHECK(ray_crossings(in, {0, 0}) == 1);
      auto ends = neighbours(in);
      std::size_t spikes = 0;
      for (uint32_t v = 0; v < n; ++v) {
        double angle = angle_deg(in.points[v], in.points[ends[v][0]], in.points[ends[v][1]]);
        if (angle < 60 - kSlack) {
          ++spikes;
          CHECK(angle >= 1 - kSlack);
          CHECK(angle <= 20 + kSlack);
          // A tip lies outside the unit circle, its neighbours on it.
          CHECK(std::hypot(in.points[v].x, in.points[v].y) > 1);
        }
      }
      CHECK(spikes >= 1);
      CHECK(spikes <= std::min<std::size_t>(3, n / 3));
    }
}

TEST_CASE("PSLG families for refinement: thin slivers of aspect 8 to 1000", "[fuzz][generators]") {
  std::size_t triangles = 0, rectangles = 0;
  for (std::size_t n : {3, 4, 5, 8, 100, 1000})
    for (uint64_t seed : {1, 2, 3, 4, 5, 6}) {
      Input in = make("pslg-thin-sliver", n, seed);
      INFO("n = " << n << ", seed " << seed);
      REQUIRE(one_loop(in));
      CHECK(contacts(in) == 0);
      double x0 = in.points[0].x, x1 = x0, y0 = in.points[0].y, y1 = y0;
      for (const Point& p : in.points)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
      const double w = x1 - x0, h = y1 - y0, aspect = std::max(w, h) / std::min(w, h);
      CHECK(aspect >= 8);
      CHECK(aspect <= 1000);
      std::size_t corners = 0;
      for (const Point& p : in.points) {
        const bool on_x = p.x == x0 || p.x == x1, on_y = p.y == y0 || p.y == y1;
        CHECK((on_x || on_y));  // every vertex on the box's boundary: exactly on a side
        corners += on_x && on_y;
      }
      CHECK((corners == 2 || corners == 4));  // a triangle's apex is on a side, not a corner
      (corners == 2 ? triangles : rectangles) += 1;
    }
  CHECK(triangles > 0);
  CHECK(rectangles > 0);
}

TEST_CASE("PSLG families for refinement: tiny segments beside a unit square", "[fuzz][generators]") {
  for (std::size_t n : {2, 3, 4, 5, 12, 101, 1000})
    for (uint64_t seed : {1, 2, 3, 4}) {
      Input in = make("pslg-tiny-features", n, seed);
      INFO("n = " << n << ", seed " << seed);
      CHECK(contacts(in) == 0);
      std::size_t sides = 0, tiny = 0;
      for (const auto& [a, b] : segments_of(in)) {
        const double length = std::hypot(b.x - a.x, b.y - a.y);
        if (length == 1) {
          ++sides;
          CHECK((a.x == b.x || a.y == b.y));
        } else {
          ++tiny;
          CHECK(std::fabs(length - 1e-4) <= 1e-12);
        }
      }
      CHECK(sides == (n >= 4 ? 4 : 0));
      CHECK(tiny == (n >= 4 ? (n - 4) / 2 : n / 2));
      // Every point but the square's corners is near one corner (1e-3 + 4e-4·23 < 0.011 for
      // 498 segments and a spare cell), and they are all near the same one.
      std::set<std::pair<bool, bool>> near_corner;
      for (const Point& p : in.points) {
        const bool corner = (p.x == 0 || p.x == 1) && (p.y == 0 || p.y == 1);
        if (corner && n >= 4) continue;
        CHECK(std::min(p.x, 1 - p.x) < 0.011);
        CHECK(std::min(p.y, 1 - p.y) < 0.011);
        CHECK(std::min(p.x, 1 - p.x) > 1e-3 - 2e-4);
        near_corner.insert({p.x > 0.5, p.y > 0.5});
      }
      CHECK(near_corner.size() <= 1);
    }
}
