// min-angle and max-area: exact comparisons, including angles and areas exactly at the bound;
// min-angle's excuse for rungs across input angles below 60° (check.h), which must be earned.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "oracle/exact.h"
#include "oracle/exact_extra.h"
#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

Report quality(const Input& in, const Mesh& m, double angle, double area) {
  return properties::check(in, m, Expect{Expectation::quality, angle, area});
}

// The bounds alone, with no segment in play (dt ignores them), so that no small input angle
// can excuse a triangle (quality would check the hull edges of a point set as segments).
Report bounds_only(const Input& in, const Mesh& m, double angle, double area) {
  return properties::check(in, m, Expect{Expectation::dt, angle, area});
}

}  // namespace

TEST_CASE("min-angle flags an angle below the bound, exactly at 45 degrees",
          "[properties][min-angle]") {
  auto in = points_input({{0, 0}, {1, 0}, {0, 1}});
  Mesh m = mesh_of(in.points, {{0, 1, 2}});  // 90, 45, 45 degrees
  CHECK(bounds_only(in, m, 45, 0).ok());     // equal is allowed
  CHECK(bounds_only(in, m, 30, 0).ok());
  auto r = bounds_only(in, m, std::nextafter(45.0, 90.0), 0);
  INFO(dump(r));
  CHECK(flags(r, "min-angle", "is below the bound", {0}));
}

TEST_CASE("min-angle decides a thin triangle and reports its vertex", "[properties][min-angle]") {
  auto in = points_input({{0, 0}, {10, 0}, {0, 1}});  // atan(0.1) = 5.7106 degrees at vertex 1
  Mesh m = mesh_of(in.points, {{0, 1, 2}});
  CHECK(bounds_only(in, m, 5.71, 0).ok());
  auto r = bounds_only(in, m, 5.72, 0);
  INFO(dump(r));
  CHECK(flags(r, "min-angle", "at vertex 1 is below", {0}, {1}));
  CHECK(ran(r, "min-angle"));
  CHECK_FALSE(ran(bounds_only(in, m, 0, 0), "min-angle"));
}

TEST_CASE("max-area flags an area above the bound, exactly", "[properties][max-area]") {
  auto in = points_input({{0, 0}, {2, 0}, {0, 1}});  // area 1
  Mesh m = mesh_of(in.points, {{0, 1, 2}});
  CHECK(bounds_only(in, m, 0, 1).ok());
  auto r = bounds_only(in, m, 0, std::nextafter(1.0, 0.0));
  INFO(dump(r));
  CHECK(flags(r, "max-area", "above the bound", {0}, {0, 1, 2}));
  // One ulp of y above 1 makes 2·area = 2 + 2^-51: above a bound of exactly 1.
  auto in2 = points_input({{0, 0}, {2, 0}, {0, std::nextafter(1.0, 2.0)}});
  CHECK(flags(bounds_only(in2, mesh_of(in2.points, {{0, 1, 2}}), 0, 1), "max-area", "above"));
  CHECK(bounds_only(in2, mesh_of(in2.points, {{0, 1, 2}}), 0, std::nextafter(1.0, 2.0)).ok());
}

TEST_CASE("quality bounds out of range are rejected", "[properties][min-angle]") {
  auto in = points_input({{0, 0}, {1, 0}, {0, 1}});
  Mesh m = mesh_of(in.points, {{0, 1, 2}});
  CHECK_THROWS_AS(quality(in, m, -1, 0), std::invalid_argument);
  CHECK_THROWS_AS(quality(in, m, 180, 0), std::invalid_argument);
  CHECK_THROWS_AS(quality(in, m, 0, -1), std::invalid_argument);
}

// --- The excuse near small input angles (check.h) ------------------------------------------

namespace {

// A wedge of `degrees` at input point 0 = (0, 0): input points x1 = (10, 0) and
// x2 = 10·(cos, sin) (1 and 2), segments s1 = [0, 1], s2 = [0, 2] and the closing [1, 2].
Input wedge(double degrees) {
  const double r = degrees * std::numbers::pi / 180;
  return Input{{{0, 0}, {10, 0}, {10 * std::cos(r), 10 * std::sin(r)}}, {{0, 1}, {0, 2}, {1, 2}},
               {}};
}

// The wedge refined in two shells, as a Ruppert refiner leaves it: split points p1 = (2.75, 0)
// and p2 = (5.5, 0) on s1, q1 (given: x2/4 up to a few ulps) and q2 = x2/2 on s2, appended in
// that order after the input points (n of them). At 20°, three triangles have an angle below
// 25°, each facing a rung, and the diagonals are the Delaunay ones by a wide margin:
//   0 (a, p1, q1)   20° at a          1 (p1, p2, q2)   no angle below 41°
//   2 (p1, q2, q1)  21.3° at q2       3 (p2, x1, x2)   no angle below 41°
//   4 (p2, x2, q2)  21.3° at x2
// (the corners q2 and x2 are within twice the farther rung end's distance from a: 5 <= 5.5 and
// 10 <= 11).
Mesh shells(const Input& in, Point q1) {
  std::vector<Point> v = in.points;
  const uint32_t n = static_cast<uint32_t>(v.size()), p1 = n, p2 = n + 1, q1i = n + 2, q2 = n + 3;
  const Point x2 = in.points[2];
  v.insert(v.end(), {{2.75, 0}, {5.5, 0}, q1, {x2.x / 2, x2.y / 2}});
  return Mesh{v, {{0, p1, q1i}, {p1, p2, q2}, {p1, q2, q1i}, {p2, 1, 2}, {p2, 2, q2}}, {}};
}

Point quarter(const Point& x) { return {x.x / 4, x.y / 4}; }  // exact: a power of two

Report quality_base(const Input& in, const Mesh& m, double angle, unsigned base) {
  Expect e{Expectation::quality, angle, 0};
  e.index_base = base;
  return properties::check(in, m, e);
}

bool has_note(const Report& r, std::string_view text) {
  for (const auto& n : r.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

std::string excuse_note(const std::string& count_and_verb, const std::string& vertices) {
  return "min-angle: " + count_and_verb + " excused as rungs across input angles below 60° at " +
         "input " + vertices + " (" + std::string(oracle::kToleranceText) + ")";
}

std::string corner_note(const std::string& count_and_verb, const std::string& where) {
  return "min-angle: " + count_and_verb + " excused as corners between two input segments at " +
         where + " (" + std::string(oracle::kToleranceText) + ")";
}

}  // namespace

TEST_CASE("min-angle excuses rungs across a 20 degree input angle and says so",
          "[properties][min-angle]") {
  const Input in = wedge(20);
  const Point a = in.points[0], x2 = in.points[2];
  // Split points exactly on their segments: the mesh is a correct quality mesh, but for three
  // triangles below 25° that the rungs excuse.
  const Mesh exact = shells(in, quarter(x2));
  auto r = quality(in, exact, 25, 0);
  INFO(dump(r));
  CHECK(r.ok());
  CHECK(ran(r, "min-angle"));
  CHECK(has_note(r, excuse_note("3 triangles below the bound are", "vertex 0")));
  CHECK(has_note(quality_base(in, exact, 25, 1), "at input vertex 1 ("));

  // q1 a rounded split point, 3 ulps into the wedge from s2 and within T of it (only min-angle
  // is asserted: the sliver between s2 and its chain a q1 q2 is domain's concern).
  Point q1 = quarter(x2);
  for (int k = 0; k < 3; ++k) q1.y = std::nextafter(q1.y, 0.0);
  REQUIRE(oracle::orient2d(a, x2, q1) < 0);
  REQUIRE(oracle::within_tolerance(a, x2, q1));
  const Mesh rounded = shells(in, q1);
  auto r1 = quality(in, rounded, 25, 0);
  INFO(dump(r1));
  CHECK(of(r1, "min-angle").empty());
  CHECK(has_note(r1, excuse_note("3 triangles below the bound are", "vertex 0")));

  // The same triangles without segments (cdt, which adds none), or with segments ignored (dt):
  // no excuse.
  Input bare = in;
  bare.segments.clear();
  auto r2 = properties::check(bare, rounded, Expect{Expectation::cdt, 25, 0});
  INFO(dump(r2));
  CHECK(of(r2, "min-angle").size() == 3);
  CHECK(flags(r2, "min-angle", "at vertex 0 is below the bound", {0}, {0}));
  CHECK(flags(r2, "min-angle", "at vertex 6 is below the bound", {2}, {6}));
  CHECK(flags(r2, "min-angle", "at vertex 2 is below the bound", {4}, {2}));
  CHECK_FALSE(has_note(r2, "excused"));
  auto r3 = properties::check(in, rounded, Expect{Expectation::dt, 25, 0});
  CHECK(of(r3, "min-angle").size() == 3);
}

TEST_CASE("min-angle excuses a rung only where |ap| <= 2|aq|", "[properties][min-angle]") {
  const Input in = wedge(20);
  const Point q = quarter(in.points[2]);  // |aq| = 2.5 up to rounding
  auto with_p = [&](double px) {
    std::vector<Point> v = in.points;
    v.insert(v.end(), {{px, 0}, q});  // vertices 3 (p) and 4 (q)
    // 0 (a, p, q): 20° at a, facing the rung (p, q); then the rest of the wedge.
    return quality(in, Mesh{v, {{0, 3, 4}, {3, 1, 2}, {3, 2, 4}}, {}}, 25, 0);
  };
  auto local = with_p(4.9);  // |ap| / |aq| = 1.96
  INFO(dump(local));
  CHECK_FALSE(flags(local, "min-angle", "", {0}));
  CHECK(has_note(local, "excused"));
  CHECK(has_note(local, excuse_note("1 triangle below the bound is", "vertex 0")));
  // At 2.04 no rung; the corner at a, between the chain edges a p and a q, is the PSLG's own
  // angle and excused as such (tried after the rung: its note is the corners').
  auto far = with_p(5.1);
  INFO(dump(far));
  CHECK_FALSE(has_note(far, "excused as rungs"));
  CHECK_FALSE(flags(far, "min-angle", "", {0}));
  CHECK(has_note(far, corner_note("1 triangle below the bound is", "input vertex 0")));
}

TEST_CASE("min-angle's rung locality is exact at |ap| = 2|aq| with duplicates merged",
          "[properties][min-angle]") {
  // A 53.13° wedge with exact lengths: s1 = [0, 1] along the x-axis, s2 = [4, 2] from a
  // duplicate of the apex through q = (3, 4), |aq| = 5. Triangle 0 (p, q, a), p = x1, has
  // angles 29.7° at p (facing a q, no rung) and 53.13° at a (facing the rung p q): both below
  // 55°, and the rung excuses the whole triangle as long as |ap| <= 10.
  auto with_x1 = [](double px) {
    Input in{{{0, 0}, {px, 0}, {6, 8}, {3, 4}, {0, 0}}, {{0, 1}, {4, 2}, {1, 2}}, {}};
    Mesh m{in.points, {{1, 3, 0}, {3, 1, 2}}, {}};  // triangle 0 listed from p
    return quality(in, m, 55, 0);
  };
  auto at = with_x1(10);
  INFO(dump(at));
  CHECK_FALSE(flags(at, "min-angle", "", {0}));
  CHECK(has_note(at, excuse_note("1 triangle below the bound is", "vertex 0")));
  auto beyond = with_x1(std::nextafter(10.0, 11.0));
  INFO(dump(beyond));
  // No rung; the corner at a, between all of s1 and the chain edge a q of s2, is excused as a
  // corner between two input segments instead.
  CHECK_FALSE(has_note(beyond, "excused as rungs"));
  CHECK_FALSE(flags(beyond, "min-angle", "", {0}));
  CHECK(has_note(beyond, corner_note("1 triangle below the bound is", "input vertex 0")));
}

TEST_CASE("min-angle excuses input angles below 60 degrees only", "[properties][min-angle]") {
  // Triangle 0 (a, p, q), p = (5, 0) and q = x2/2 the midpoints of s1 and s2: every angle is
  // below 62° (59° or 61° at a, the others 60.5° or 59.5°); the corner at a faces the rung p q,
  // the others face pieces of s1 and s2. (At 61° the closing segment meets s1 and s2 at 59.5°,
  // which may excuse triangles 1 and 2; only triangle 0 is asserted.)
  auto one = [](double degrees) {
    const Input in = wedge(degrees);
    std::vector<Point> v = in.points;
    v.insert(v.end(), {{5, 0}, {in.points[2].x / 2, in.points[2].y / 2}});
    return quality(in, Mesh{v, {{0, 3, 4}, {3, 1, 2}, {3, 2, 4}}, {}}, 62, 0);
  };
  auto r59 = one(59);
  INFO(dump(r59));
  CHECK_FALSE(flags(r59, "min-angle", "", {0}));
  CHECK(has_note(r59, "excused as rungs across input angles below 60° at input vertex 0 ("));
  // At 61° no rung at all (none at x1 either: |x1 x2| > 2|x1 p|); the corners at a (triangle 0)
  // and at x1 (triangle 1, between s1 and the closing segment) are the PSLG's own.
  auto r61 = one(61);
  INFO(dump(r61));
  CHECK_FALSE(has_note(r61, "excused as rungs"));
  CHECK_FALSE(flags(r61, "min-angle", "", {0}));
  CHECK(has_note(r61, corner_note("2 triangles below the bound are", "input vertices 0, 1")));
}

TEST_CASE("min-angle still flags a skinny triangle whose short edge is no rung",
          "[properties][min-angle]") {
  // Triangle 3 (p2, x1, x2) split at z = (8.2, 0.05), vertex 7, on no segment: the new
  // triangle 3 (p2, x1, z) has 1.06° at p2 and 1.59° at x1, facing the edges to z; the other
  // two, 5 (x1, x2, z) and 6 (x2, p2, z), have no angle below 29°. (The split is not Delaunay;
  // only min-angle is asserted.)
  const Input in = wedge(20);
  Mesh m = shells(in, quarter(in.points[2]));
  m.vertices.push_back({8.2, 0.05});
  m.triangles[3] = {4, 1, 7};
  m.triangles.insert(m.triangles.end(), {{1, 2, 7}, {2, 4, 7}});
  auto r = quality(in, m, 25, 0);
  INFO(dump(r));
  CHECK(of(r, "min-angle").size() == 1);
  CHECK(flags(r, "min-angle", "at vertex 4 is below the bound", {3}, {4}));
  CHECK(has_note(r, excuse_note("3 triangles below the bound are", "vertex 0")));
}

TEST_CASE("min-angle does not excuse a rung whose end is farther than T from its segment",
          "[properties][min-angle]") {
  const Input in = wedge(20);
  // T = 2^-40·|x2.x| ≈ 8.5e-12 for q1 against s2; moving q1 by δ in y moves it δ·cos 20°.
  auto moved = [&](double delta) {
    Point q1 = quarter(in.points[2]);
    q1.y -= delta;
    return quality(in, shells(in, q1), 25, 0);
  };
  auto inside = moved(4e-12);  // 3.8e-12 from s2
  INFO(dump(inside));
  CHECK(of(inside, "min-angle").empty());
  CHECK(has_note(inside, "3 triangles below the bound are excused"));
  auto outside = moved(2e-11);  // 1.9e-11 from s2
  INFO(dump(outside));
  CHECK(of(outside, "min-angle").size() == 2);
  CHECK(flags(outside, "min-angle", "at vertex 0 is below the bound", {0}, {0}));
  CHECK(flags(outside, "min-angle", "at vertex 6 is below the bound", {2}, {6}));
  CHECK(has_note(outside, excuse_note("1 triangle below the bound is", "vertex 0")));  // 4
  // Just inside and just outside T, where only the exact test can tell.
  const double t = std::ldexp(in.points[2].x, -40), cos20 = std::cos(20 * std::numbers::pi / 180);
  CHECK(of(moved(0.97 * t / cos20), "min-angle").empty());
  CHECK(of(moved(1.03 * t / cos20), "min-angle").size() == 2);
}

TEST_CASE("min-angle's rung test agrees with the oracle's exact tests on random rungs",
          "[properties][min-angle]") {
  // Random wedges of 5° … 50° anywhere, rung ends at random distances from their segments
  // around T and at ratios around 2 (where the floating filters must defer to the oracle):
  // triangle (a, p, q) is excused exactly when within_tolerance and compare_twice_distance say.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int excused = 0, flagged = 0;
  for (int trial = 0; trial < 2500; ++trial) {
    const double theta = (5 + 45 * u(rng)) * std::numbers::pi / 180;
    const double phi = 2 * std::numbers::pi * u(rng);
    const double scale = std::ldexp(1.0, int(40 * u(rng)) - 20);
    const Point a{scale * (u(rng) - 0.5) * 100, scale * (u(rng) - 0.5) * 100};
    auto ray = [&](double angle, double length) {
      return Point{a.x + length * std::cos(angle), a.y + length * std::sin(angle)};
    };
    const Point x1 = ray(phi, 10 * scale), x2 = ray(phi + theta, 10 * scale);
    const double t1 = 0.3 + 0.6 * u(rng);
    double t2 = u(rng) < 0.5 ? t1 * (0.4 + 2.1 * u(rng))
                             : t1 * (u(rng) < 0.5 ? 0.5 : 2) * (1 + 1e-14 * (u(rng) - 0.5) * 10);
    t2 = std::min(t2, 1.0);
    const double m = std::max({std::abs(a.x), std::abs(a.y), std::abs(x1.x), std::abs(x1.y),
                               std::abs(x2.x), std::abs(x2.y)});
    auto off = [&] { return (u(rng) - 0.5) * 6 * std::ldexp(m, -40) * (u(rng) < 0.2 ? 0 : 1); };
    const double o1 = off(), o2 = off();
    Point p = ray(phi, t1 * 10 * scale), q = ray(phi + theta, t2 * 10 * scale);
    p = {p.x - o1 * std::sin(phi), p.y + o1 * std::cos(phi)};
    q = {q.x - o2 * std::sin(phi + theta), q.y + o2 * std::cos(phi + theta)};
    Input in{{a, x1, x2, p, q}, {{0, 1}, {0, 2}}, {}};
    Mesh mesh = mesh_of(in.points, {{0, 3, 4}});
    if (oracle::orient2d(a, p, q) <= 0) continue;
    const bool expect = oracle::within_tolerance(a, x1, p) && oracle::within_tolerance(a, x2, q) &&
                        oracle::compare_twice_distance(a, p, q) <= 0 &&
                        oracle::compare_twice_distance(a, q, p) <= 0;
    auto r = quality(in, mesh, 60, 0);  // the angle at a is below 60°
    // As a rung: a corner excuse (constraints.h chains a p and a q) must not stand in for it.
    const bool is_excused = has_note(r, "excused as rungs");
    INFO("trial " << trial << " (" << (expect ? "excusable" : "not excusable") << ")\n" << dump(r));
    REQUIRE(is_excused == expect);
    if (expect) REQUIRE_FALSE(flags(r, "min-angle", "", {0}));
    (expect ? excused : flagged) += 1;
  }
  CHECK(excused > 300);
  CHECK(flagged > 300);
}

TEST_CASE("min-angle excuses nothing where two segments lie along one ray",
          "[properties][min-angle]") {
  // s1 = [0, 1] and s2 = [0, 2] overlap along the x-axis (an input angle of 0°), and s3 = [0, 6]
  // makes 30° with both. The edge (3, 4) has an end on s1 and on s2, locally, with the corner
  // (2.5, 2) near a, but triangle 0's 28° there faces no wedge.
  const double r = 30 * std::numbers::pi / 180;
  Input in{{{0, 0}, {10, 0}, {5, 0}, {2, 0}, {3, 0}, {2.5, 2}, {std::cos(r), std::sin(r)}},
           {{0, 1}, {0, 2}, {0, 6}},
           {}};
  Mesh m = mesh_of(in.points, {{3, 4, 5}});
  auto r0 = quality(in, m, 30, 0);
  INFO(dump(r0));
  CHECK(flags(r0, "min-angle", "at vertex 5 is below the bound", {0}, {5}));
  CHECK_FALSE(has_note(r0, "excused"));
}

TEST_CASE("min-angle finds a small input angle among many segments at a vertex",
          "[properties][min-angle]") {
  // Segments from a = (0, 0) at 150°, 250°, 350° and twice at 5° (the same ray exactly: the
  // second ends at x5/2). Only 350° and 5° make less than 60°: neighbours across the positive
  // x-axis, not in input order. Triangle (a, p, q) has 15° at a, facing the rung p q.
  auto at = [](double degrees, double length) {
    const double r = degrees * std::numbers::pi / 180;
    return Point{length * std::cos(r), length * std::sin(r)};
  };
  const Point x5 = at(5, 10), x350 = at(350, 10);
  Input in{{{0, 0}, at(150, 10), x5, at(250, 10), x350, {x5.x / 2, x5.y / 2},
            {x350.x / 2, x350.y / 2}},
           {{0, 1}, {0, 5}, {0, 3}, {4, 0}, {2, 0}},
           {}};
  // p = x350/2 and q = x5/2, on both 5° segments; then p = x350 and q = x5, on the long one only.
  for (Triangle t : {Triangle{0, 6, 5}, Triangle{0, 4, 2}}) {
    Mesh m = mesh_of(in.points, {t});
    auto r = quality(in, m, 25, 0);
    INFO(dump(r));
    CHECK(of(r, "min-angle").empty());
    CHECK(has_note(r, excuse_note("1 triangle below the bound is", "vertex 0")));
  }
  // Without the 5° segments only wide angles remain at a.
  in.segments = {{0, 1}, {0, 3}, {4, 0}};
  Mesh m = mesh_of(in.points, {{0, 6, 5}});
  CHECK(flags(quality(in, m, 25, 0), "min-angle", "at vertex 0 is below the bound", {0}, {0}));
}

TEST_CASE("min-angle excuses a rung's triangle only with its corner near the apex",
          "[properties][min-angle]") {
  // The rung p = (2.5, 0), q = x2/4 of the 20° wedge, and a corner r on the bisector at
  // distance d from a: triangle (p, r, q) has its only angle below 25° at r, facing the rung,
  // and is excused while |ar| <= 2·max(|ap|, |aq|) = 5 (up to rounding of q).
  const Input in = wedge(20);
  const double bisector = 10 * std::numbers::pi / 180;
  auto with_corner = [&](double d) {
    std::vector<Point> v = in.points;
    v.insert(v.end(), {{2.5, 0}, {d * std::cos(bisector), d * std::sin(bisector)},
                       quarter(in.points[2])});
    REQUIRE(oracle::orient2d(v[3], v[4], v[5]) > 0);
    return quality(in, Mesh{v, {{3, 4, 5}}, {}}, 25, 0);
  };
  auto near = with_corner(4.9);
  INFO(dump(near));
  CHECK(of(near, "min-angle").empty());
  CHECK(has_note(near, "1 triangle below the bound is excused"));
  auto far = with_corner(5.1);
  INFO(dump(far));
  CHECK(flags(far, "min-angle", "at vertex 4 is below the bound", {0}, {4}));
}

TEST_CASE("min-angle excuses rungs across a small angle where two segments cross",
          "[properties][min-angle]") {
  // s1 = [(-10, 0), (10, 0)] and s2 = [-x2, x2], x2 = 10·(cos 20°, sin 20°), cross at 20° (and
  // 160°) at the origin, Steiner vertex 4. p = (2.5, 0) and p' = (-2.5, 0) lie on s1 on either
  // side, q = x2/4 on s2. Bound 55°. Then all of it moved by (0.1, 0.3): every point rounded,
  // the crossing vertex computed, a few ulps off s2.
  const double t = 20 * std::numbers::pi / 180;
  const Point x2{10 * std::cos(t), 10 * std::sin(t)};
  for (const Point o : {Point{0, 0}, Point{0.1, 0.3}}) {
    auto at = [&](double x, double y) { return Point{o.x + x, o.y + y}; };
    Input in{{at(-10, 0), at(10, 0), at(-x2.x, -x2.y), at(x2.x, x2.y)}, {{0, 1}, {2, 3}}, {}};
    const Point &a2 = in.points[2], &b2 = in.points[3];
    // Where s2 meets the line y = o.y (that of s1), in doubles.
    const Point c{a2.x + (o.y - a2.y) * (b2.x - a2.x) / (b2.y - a2.y), o.y};
    INFO("offset (" << o.x << ", " << o.y << "), crossing vertex " << oracle::orient2d(a2, b2, c)
                    << " off s2");
    REQUIRE(oracle::within_tolerance(a2, b2, c));
    std::vector<Point> v = in.points;
    v.insert(v.end(), {c, at(2.5, 0), at(-2.5, 0), at(x2.x / 4, x2.y / 4), at(0, -4.9),
                       at(4 * std::cos(t / 2), 4 * std::sin(t / 2))});  // vertices 4 … 9
    // Across the 20° wedge: 0 (c, p, q), 20° at the crossing; 1 (p, r', q), 31° at r'.
    auto acute = quality(in, Mesh{v, {{4, 5, 7}, {5, 9, 7}}, {}}, 55, 0);
    INFO(dump(acute));
    CHECK(of(acute, "min-angle").empty());
    CHECK(has_note(acute, "min-angle: 2 triangles below the bound are excused as rungs across "
                          "input angles below 60° at crossings of segments at vertex 4 ("));
    // Across the 160° wedge: 1 (p', r, q) has 49° at r = (0, -4.9), facing the edge p' q, whose
    // ends lie on the rays toward (-10, 0) and x2. (Triangle 0 keeps the crossing a mesh
    // vertex; the two overlap, which min-angle does not mind.)
    auto obtuse = quality(in, Mesh{v, {{4, 5, 7}, {6, 8, 7}}, {}}, 55, 0);
    INFO(dump(obtuse));
    CHECK(flags(obtuse, "min-angle", "at vertex 8 is below the bound", {1}, {8}));
    CHECK(of(obtuse, "min-angle").size() == 1);
  }
}

TEST_CASE("min-angle excuses a corner between two input segments, however uneven",
          "[properties][min-angle]") {
  // The refiner's uneven corner: the 10° wedge with p = (7.5, 0) on s1 and q = x2/4 on s2,
  // |ap| = 3|aq|: triangle 0 (a, p, q) has 10° at a and 4.9° at p, no rung (the ratio is 3),
  // but both edges at a are on the chains of s1 and s2. Bound 12°: triangle 2 (p, x2, q) has
  // 14.9° at q, the rest more.
  const Input in = wedge(10);
  auto with_p = [&](double px) {
    std::vector<Point> v = in.points;
    v.insert(v.end(), {{px, 0}, quarter(in.points[2])});  // vertices 3 (p) and 4 (q)
    return Mesh{v, {{0, 3, 4}, {3, 1, 2}, {3, 2, 4}}, {}};
  };
  auto uneven = quality(in, with_p(7.5), 12, 0);
  INFO(dump(uneven));
  CHECK(of(uneven, "min-angle").empty());
  CHECK(has_note(uneven, corner_note("1 triangle below the bound is", "input vertex 0")));
  CHECK_FALSE(has_note(uneven, "excused as rungs"));
  // At |ap| = 1.5|aq| the rung, tried first, takes the same corner (triangle 2 then has 5.9° at
  // x2, between the diagonal x2 p and s2, and stays flagged).
  auto even = quality(in, with_p(3.75), 12, 0);
  INFO(dump(even));
  CHECK_FALSE(flags(even, "min-angle", "", {0}));
  CHECK(flags(even, "min-angle", "at vertex 2 is below the bound", {2}, {2}));
  CHECK(has_note(even, excuse_note("1 triangle below the bound is", "vertex 0")));
  CHECK_FALSE(has_note(even, "excused as corners"));

  // The same corner with one edge a diagonal: z = 2.5·(cos 5°, sin 5°), on no segment, splits
  // the wedge at a into triangle 0 (a, p, z), between the chain edge a p and the diagonal a z,
  // and triangle 1 (a, z, x2), between the diagonal and s2 (5° at a each, 1.7° at x2). The
  // edges facing a (p z, z x2) have an end on no segment: no rung either.
  std::vector<Point> v = in.points;
  const double five = 5 * std::numbers::pi / 180;
  v.insert(v.end(), {{7.5, 0}, {2.5 * std::cos(five), 2.5 * std::sin(five)}});  // 3 (p), 4 (z)
  auto diagonal = quality(in, Mesh{v, {{0, 3, 4}, {0, 4, 2}, {3, 1, 2}, {3, 2, 4}}, {}}, 12, 0);
  INFO(dump(diagonal));
  CHECK(flags(diagonal, "min-angle", "at vertex 0 is below the bound", {0}, {0}));
  CHECK(flags(diagonal, "min-angle", "at vertex 0 is below the bound", {1}, {0}));
  CHECK_FALSE(has_note(diagonal, "excused as corners"));
}

TEST_CASE("min-angle excuses a corner at a crossing between two segments' chain edges",
          "[properties][min-angle]") {
  // s1 = [(-10, 0), (10, 0)] and s2 = [-y, y], y = (10/3)·(cos 20°, sin 20°), cross at the
  // origin, Steiner vertex 4, split into four chain edges. Triangles 0 (c, x1, y) and
  // 2 (c, -x1, -y) have 20° at c, facing edges whose ends are 3 times farther from c on s1 than
  // on s2 (no rung); triangles 1 (c, y, -x1) and 3 (c, -y, x1) have 160° at c and about 5° and
  // 15° at their ends, between a chain edge and the edge (y, -x1), on no segment: no corner,
  // and no rung (the apex c would be an end of the facing edge). cdt: no hull segments.
  const double t = 20 * std::numbers::pi / 180;
  const Point y{10.0 / 3 * std::cos(t), 10.0 / 3 * std::sin(t)};
  Input in{{{-10, 0}, {10, 0}, {-y.x, -y.y}, y}, {{0, 1}, {2, 3}}, {}};
  std::vector<Point> v = in.points;
  v.push_back({0, 0});
  REQUIRE(oracle::within_tolerance(in.points[2], in.points[3], v[4]));
  const Mesh m{v, {{4, 1, 3}, {4, 3, 0}, {4, 0, 2}, {4, 2, 1}}, {}};
  auto r = properties::check(in, m, Expect{Expectation::cdt, 25, 0});
  INFO(dump(r));
  CHECK_FALSE(flags(r, "min-angle", "", {0}));
  CHECK_FALSE(flags(r, "min-angle", "", {2}));
  CHECK(flags(r, "min-angle", "is below the bound", {1}));
  CHECK(flags(r, "min-angle", "is below the bound", {3}));
  CHECK(has_note(r, corner_note("2 triangles below the bound are",
                                "crossings of segments at vertex 4")));
  CHECK_FALSE(has_note(r, "excused as rungs"));
  // Without s2 the edges c y and c -y are on no segment: the 20° corners are flagged too.
  Input lone = in;
  lone.segments.pop_back();
  auto r1 = properties::check(lone, m, Expect{Expectation::cdt, 25, 0});
  INFO(dump(r1));
  CHECK(flags(r1, "min-angle", "at vertex 4 is below the bound", {0}, {4}));
  CHECK(flags(r1, "min-angle", "at vertex 4 is below the bound", {2}, {4}));
  CHECK_FALSE(has_note(r1, "excused"));
}

TEST_CASE("min-angle excuses a triangle facing an edge between input points within T",
          "[properties][min-angle]") {
  // Segments s1 = [(1, 0), (3, 1)] and s2 = [(1, 1e-13), (3, 2)] start 1e-13 apart (T, with M
  // the larger |coordinate| of the two starts, is 2^-40, about 9.1e-13): the input's own
  // feature at the scale of rounding. Triangle (a1, a2, r) with r = (3, 0.5) has about 2.7e-12
  // degrees at r, facing the edge a1 a2; it is no rung (r is far from both ends) and no corner
  // (the angle at r is between no segments).
  Input in{{{1, 0}, {3, 1}, {1, 1e-13}, {3, 2}}, {{0, 1}, {2, 3}}, {}};
  auto with = [&](const Input& input, Point r) {
    std::vector<Point> v = input.points;
    v.push_back(r);  // vertex 4
    return Mesh{v, {{0, 4, 2}}, {}};
  };
  auto near = properties::check(in, with(in, {3, 0.5}), Expect{Expectation::cdt, 20, 0});
  INFO(dump(near));
  CHECK(of(near, "min-angle").empty());
  CHECK(has_note(near, "min-angle: 1 triangle below the bound is excused as facing an edge "
                       "between two input points within T of each other (a feature of the input "
                       "at the scale of rounding) at input vertex "));
  // 1e-11 apart, beyond T: the same triangle is flagged.
  Input far = in;
  far.points[2] = {1, 1e-11};
  auto r1 = properties::check(far, with(far, {3, 0.5}), Expect{Expectation::cdt, 20, 0});
  INFO(dump(r1));
  CHECK(flags(r1, "min-angle", "at vertex 4 is below the bound", {0}, {4}));
  CHECK_FALSE(has_note(r1, "excused"));
  // The edge's ends must be input points: with a2 a Steiner vertex at the same place the
  // triangle is flagged (a refiner's own point so near an input point is no input feature).
  Input lone{{{1, 0}, {3, 1}, {3, 2}}, {{0, 1}, {0, 2}}, {}};
  std::vector<Point> v = lone.points;
  v.insert(v.end(), {{3, 0.5}, {1, 1e-13}});  // vertices 3 (r) and 4 (a2, Steiner)
  auto r2 = properties::check(lone, Mesh{v, {{0, 3, 4}}, {}}, Expect{Expectation::cdt, 20, 0});
  INFO(dump(r2));
  CHECK(flags(r2, "min-angle", "at vertex 3 is below the bound", {0}, {3}));
  CHECK_FALSE(has_note(r2, "excused as facing"));
}
