// The refiner against the truth: on every PSLG family (3 … 10^3 points, two seeds) and on
// uniform points, at 20 and 30 degrees, carved and keeping the hull, the exact checkers certify
// the quality properties (valid, vertices, euler, constraints through the rounded split points,
// domain, constrained-delaunay, min-angle with its excuse near input angles below 60 degrees),
// except on nearly parallel bundles (segments a few ulps apart), where a bound may be missed
// only where refine reported giving up, and its budget is smaller;
// with an area bound too; the Steiner budget stops cleanly; and the bound is reached where no
// input angle excuses anything.
#include <catch2/catch.hpp>

#include <cmath>
#include <exception>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "fuzz/generators.h"
#include "impl/cdt/refine.h"
#include "predicates/kernel.h"
#include "properties/check.h"
#include "registry/registry.h"

using namespace circumspect;

namespace {

std::string summary(const properties::Report& report) {
  std::string out;
  for (std::size_t i = 0; i < report.violations.size() && i < 5; ++i)
    out += report.violations[i].property + ": " + report.violations[i].reason + "\n";
  for (const std::string& note : report.notes) out += "note: " + note + "\n";
  return out;
}

struct Refined {
  Mesh mesh;
  impl::RefineStats stats;
  std::vector<std::string> warnings;
};

Refined refine(const Input& in, double angle, double area, bool keep_hull,
               std::size_t budget = 200'000) {
  Options options;
  options.min_angle_deg = angle;
  options.max_area = area;
  options.keep_convex_hull = keep_hull;
  options.max_steiner = budget;
  Refined r;
  options.warn = [&](const std::string& w) { r.warnings.push_back(w); };
  try {
    r.mesh = impl::refine(in, options, &r.stats);
  } catch (const std::exception& e) {
    FAIL("threw: " << e.what());
  }
  return r;
}

properties::Report certify(const Input& in, const Mesh& mesh, double angle, double area,
                           bool keep_hull) {
  properties::Expect expect;
  expect.kind = properties::Expectation::quality;
  expect.min_angle_deg = angle;
  expect.max_area = area;
  expect.keep_convex_hull = keep_hull;
  return properties::check(in, mesh, expect);
}

// The smallest angle of the mesh, in degrees (floating point: for messages and margins only).
double smallest_angle(const Mesh& mesh) {
  double least = 180;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const Point &a = mesh.vertices[t[k]], &b = mesh.vertices[t[(k + 1) % 3]],
                  &c = mesh.vertices[t[(k + 2) % 3]];
      const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
      least = std::min(least, std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 /
                                  std::numbers::pi);
    }
  return least;
}

Input square_with_hole() {
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  Input in;
  in.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (auto [x, y] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
    in.points.push_back({3.7 + c * x - s * y, 6.1 + s * x + c * y});
  in.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  in.holes = {{3.7, 6.1}};
  return in;
}

}  // namespace

TEST_CASE("refine is registered as a refiner that claims quality", "[refine]") {
  const Implementation* impl = find_implementation("refine");
  REQUIRE(impl != nullptr);
  CHECK(impl->kind == ImplKind::refine);
  CHECK(impl->expect == "quality");
}

TEST_CASE("refine: every PSLG family at 20 and 30 degrees is certified", "[refine]") {
  for (const auto& family : fuzz::families()) {
    if (!family.pslg && family.name != "uniform") continue;
    for (std::size_t n : {3, 10, 100, 1000})
      for (uint64_t seed : {1, 2})
        for (double angle : {20.0, 30.0})
          for (bool keep : {false, true}) {
            const Input in = family.generate(n, seed);
            INFO(family.name << " n=" << n << " seed=" << seed << " --min-angle " << angle
                             << (keep ? " --convex-hull" : ""));
            // Bundles of segments ulps apart (pslg-nearly-parallel) and segments ending an ulp
            // from another (pslg-near-crossing) too: refine leaves triangles there, which the
            // checker excuses (README: what is guaranteed).
            const Refined r = refine(in, angle, 0, keep, 200'000);
            INFO("smallest angle " << smallest_angle(r.mesh) << ", Steiner points "
                                   << r.mesh.vertices.size() - in.points.size());
            CHECK_FALSE(r.stats.stopped);
            const properties::Report report = certify(in, r.mesh, angle, 0, keep);
            INFO(summary(report));
            REQUIRE(report.ok());
          }
  }
}

TEST_CASE("refine: small bundles of segments ulps apart are certified on more seeds", "[refine]") {
  // pslg-nearly-parallel beyond the seeds of the family test, with the hull kept, where the
  // clusters of bundle ends sit on the hull: at 16, 20 and 24 points, seeds 1 to 5, 20 and 30
  // degrees, 7b1c2f9 missed the bound in all 30 cases, and with a circumcentre beyond the
  // boundary splitting only a piece whose diametral circle held it, 12 of 30.
  const fuzz::Family* family = fuzz::find_family("pslg-nearly-parallel");
  REQUIRE(family != nullptr);
  for (std::size_t n : {16, 20, 24})
    for (uint64_t seed = 1; seed <= 5; ++seed)
      for (double angle : {20.0, 30.0}) {
        const Input in = family->generate(n, seed);
        INFO("n=" << n << " seed=" << seed << " --min-angle " << angle << " --convex-hull");
        const Refined r = refine(in, angle, 0, true, 200'000);
        CHECK_FALSE(r.stats.stopped);
        const properties::Report report = certify(in, r.mesh, angle, 0, true);
        INFO(summary(report));
        CHECK(report.ok());
      }
}

TEST_CASE("refine: the square with a square hole reaches 33 degrees and an area bound",
          "[refine]") {
  const Input in = square_with_hole();
  for (double angle : {20.0, 25.0, 30.0, 33.0}) {
    const Refined r = refine(in, angle, 0, false);
    INFO("--min-angle " << angle << ": smallest angle " << smallest_angle(r.mesh));
    const properties::Report report = certify(in, r.mesh, angle, 0, false);
    INFO(summary(report));
    REQUIRE(report.ok());
    // No input angle below 60 degrees: nothing may be excused, the bound holds everywhere.
    CHECK(smallest_angle(r.mesh) >= angle - 1e-9);
    CHECK(r.stats.corners + r.stats.unplaceable + r.stats.unsplittable + r.stats.ulp_apexes +
              r.stats.flat ==
          0);
  }
  const Refined r = refine(in, 25, 0.05, false);
  const properties::Report report = certify(in, r.mesh, 25, 0.05, false);
  INFO(summary(report));
  REQUIRE(report.ok());
  CHECK(r.mesh.triangles.size() > 96 / 0.05 * 0.9);  // the domain's area is 96
}

TEST_CASE("refine: a 5 degree input angle is left, excused, and the rest reaches the bound",
          "[refine]") {
  // A square with a spike of apex angle 5 degrees on its right side.
  const double length = 0.35 / std::tan(2.5 * std::numbers::pi / 180);
  Input in;
  in.points = {{0, 0}, {4, 0}, {4, 1.65}, {4 + length, 2}, {4, 2.35}, {4, 4}, {0, 4}};
  for (uint32_t i = 0; i < 7; ++i) in.segments.push_back({i, (i + 1) % 7});
  for (double angle : {20.0, 30.0}) {
    const Refined r = refine(in, angle, 0, false);
    const properties::Report report = certify(in, r.mesh, angle, 0, false);
    INFO("--min-angle " << angle << "\n" << summary(report));
    REQUIRE(report.ok());
    CHECK(smallest_angle(r.mesh) < angle);  // the spike's own angle stays
    CHECK(r.stats.corners > 0);
  }
}

TEST_CASE("refine: the Steiner budget stops cleanly with a CDT of the vertices", "[refine]") {
  const Input in = square_with_hole();
  const Refined r = refine(in, 30, 0.001, false, 50);
  CHECK(r.stats.stopped);
  CHECK(r.mesh.vertices.size() == in.points.size() + 50);
  bool said = false;
  for (const std::string& w : r.warnings) said = said || w.find("Steiner budget") != std::string::npos;
  CHECK(said);
  // Without the bounds it is still a valid constrained Delaunay mesh of the domain...
  const properties::Report report = certify(in, r.mesh, 0, 0, false);
  INFO(summary(report));
  CHECK(report.ok());
  // ... and with them the checker sees what is left.
  CHECK_FALSE(certify(in, r.mesh, 30, 0.001, false).ok());
}

TEST_CASE("refine: bounds out of range are input errors", "[refine]") {
  Options options;
  options.min_angle_deg = 60;
  CHECK_THROWS(impl::refine(square_with_hole(), options));
  options.min_angle_deg = 20;
  options.max_area = -1;
  CHECK_THROWS(impl::refine(square_with_hole(), options));
}

TEST_CASE("refine: a segment ending an ulp from another bends it, and the bound holds",
          "[refine]") {
  // Segment 5-6 ends an ulp above segment 4-7 (exactly on it would be (5, 1.5)), meeting it at
  // 73 and 107 degrees. Refinement cannot remove the sliver between the end and the segment
  // (splits would follow it down to an ulp); bent through the end, segment 4-7 has no sliver,
  // and nothing below 60 degrees is left, so the bound must hold everywhere, with no give-up.
  // Before the bend this left 1e-14 degree slivers (pslg-near-crossing with --convex-hull).
  const Input in{{{-1, -1}, {11, -1}, {11, 9}, {-1, 9}, {0, 0},
                  {5, std::nextafter(1.5, 2.0)}, {5, 8}, {10, 3}},
                 {{4, 7}, {5, 6}},
                 {}};
  REQUIRE(predicates::Exact::orient2d(in.points[4], in.points[7], in.points[5]) > 0);
  for (double angle : {20.0, 30.0}) {
    const Refined r = refine(in, angle, 0, true);
    const properties::Report report = certify(in, r.mesh, angle, 0, true);
    INFO("--min-angle " << angle << ": " << summary(report));
    CHECK(report.ok());
    CHECK(r.stats.bent == 1);
    CHECK(r.stats.ulp_apexes + r.stats.unplaceable + r.stats.unsplittable + r.stats.corners +
              r.stats.rungs + r.stats.flat ==
          0);
  }
}

TEST_CASE("refine: a boundary piece beside an ulp-thin sliver is split inside the domain",
          "[refine]") {
  // corpus/fuzz_refine/hull-sliver-inward.poly, from pslg-near-crossing (1000 points, seed 2):
  // segment 3-2 ends an ulp inside segment 0-1, which is on the hull. The hull is bent through
  // the end (the sliver beyond leaves the domain), and then no rounded split point of the
  // piece 2-1 keeps that sliver counter-clockwise: the 9.1 degree triangle (3, 2, 1) on it was
  // left. The piece is now split a few ulps inside instead, and the bound holds.
  const Input in{{{50.70607337236116, 1.4442678039022627},
                  {52.954247417676974, 2.829307828677311},
                  {51.20563561293935, 1.7520347668332408},
                  {51.032505609842474, 2.0330565224977173},
                  {50.5, 4},
                  {53, 4.5}},
                 {{0, 1}, {3, 2}},
                 {}};
  REQUIRE(predicates::Exact::orient2d(in.points[0], in.points[1], in.points[2]) > 0);
  for (double angle : {20.0, 30.0}) {
    const Refined r = refine(in, angle, 0, true);
    const properties::Report report = certify(in, r.mesh, angle, 0, true);
    INFO("--min-angle " << angle << ": " << summary(report));
    CHECK(report.ok());
    CHECK(r.stats.bent >= 1);
    CHECK(r.stats.inward >= 1);
    CHECK(r.stats.unsplittable + r.stats.unplaceable + r.stats.ulp_apexes + r.stats.flat == 0);
  }
}

TEST_CASE("refine: no point is put beside an edge below 2^-44 of the coordinates",
          "[refine]") {
  // Bundles of segments a few ulps apart (pslg-nearly-parallel): a bad triangle whose shortest
  // edge is below 2^-44 of its coordinates is left, counted as unplaceable, as splits stop at
  // 2^-44; one within 2^-40 of two segments not on one line is left too, counted as flat. Points
  // put there made more such triangles: at 100 points, seed 2, 20 degrees, 19,508
  // circumcentres and off-centres within 2^-39 of one point until the budget of 2·10^4 stopped
  // it; at 10 points, seed 1, 30 degrees, a 24.3 degree triangle was left. What is left there
  // the checker excuses (rungs and corners at the cluster of bundle ends, features of the input
  // within T).
  const fuzz::Family* family = fuzz::find_family("pslg-nearly-parallel");
  REQUIRE(family != nullptr);
  for (const auto& [n, seed, angle] : {std::tuple{10, 1, 30.0}, {10, 2, 30.0}, {100, 2, 20.0}}) {
    const Input in = family->generate(std::size_t(n), uint64_t(seed));
    const Refined r = refine(in, angle, 0, true, 20'000);
    INFO("n=" << n << " seed=" << seed << " --min-angle " << angle << ": "
              << r.mesh.vertices.size() << " vertices");
    CHECK_FALSE(r.stats.stopped);
    const properties::Report report = certify(in, r.mesh, angle, 0, true);
    INFO(summary(report));
    CHECK(report.ok());
    CHECK(r.stats.unplaceable + r.stats.flat > 0);
  }
  // Seed 1 at 100 points and 20 degrees: 986 vertices when the sides leaving a cluster of
  // bundle ends ulps apart met at none of its vertices (find_apexes), 349 since.
  const Input in = family->generate(100, 1);
  const Refined r = refine(in, 20, 0, true, 20'000);
  INFO(r.mesh.vertices.size() << " vertices");
  CHECK(r.mesh.vertices.size() < 600);
}

TEST_CASE("refine: a point hidden behind a subsegment splits it instead", "[refine]") {
  // corpus/fuzz_refine/fuzz-hidden-offcentre-e71c8954.poly: the off-centre of the 5.1 degree
  // triangle (0, 1, 4) lies behind subsegment 0-4 without encroaching it. Inserted there, it
  // left the triangle in place (no flip crosses a constraint) and the triangle was dropped
  // unfixed, with no give-up reported. Coordinates near 1e261, where squares overflow.
  const Input in{{{4.4226219096013167e+260, 9.588406154165715e+260},
                  {4.669572521688305e+260, 1.147677814227279e+261},
                  {8.198998023350281e+260, 4.6710715556925093e+260},
                  {9.840252457851037e+260, 9.840252457850897e+260},
                  {6.150157786156811e+259, 2.0295520694317474e+261},
                  {4.6148425334512256e+260, 7.292903556890749e-304},
                  {7.298242337388673e-304, 2.0537715269193115e-289},
                  {-9.840252457851037e+260, 9.840252457850897e+260}},
                 {{4, 0}, {5, 6}, {0, 2}, {3, 3}, {3, 1}, {4, 0}, {6, 0}, {0, 0}, {0, 0}},
                 {{0, 0}}};
  const Refined r = refine(in, 20, 0, true);
  const properties::Report report = certify(in, r.mesh, 20, 0, true);
  INFO(summary(report));
  CHECK(report.ok());  // before: min-angle, the 5.1 degree triangle, with no give-up reported
}

TEST_CASE("refine: a vertex an ulp from a segment is left, and counted", "[refine]") {
  // Input vertex 4 = (66, 2) is the midpoint of segment 11-13 of the fuzz_refine finding
  // ulp-cascade-256b, up to rounding: the segment passes about 1e-15 from it. Splits cannot
  // resolve that, so refine does not let the vertex encroach the pieces beside it; the flat
  // triangles left there must be counted, so that no bound is missed silently.
  const Input in{{{30, -20}, {100, -20}, {100, 20}, {30, 20}, {66, 2},
                  {45.09650428218948, -0.3587460596833836}, {86.90349571781053, 4.358746059683384}},
                 {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {5, 6}},
                 {}};
  const Refined r = refine(in, 20, 0, false);
  const properties::Report report = certify(in, r.mesh, 20, 0, false);
  INFO(summary(report));
  for (const auto& v : report.violations) CHECK((v.property == "min-angle" || v.property == "max-area"));
  CHECK(r.stats.ulp_apexes > 0);
  if (!report.ok())
    CHECK(r.stats.ulp_apexes + r.stats.unplaceable + r.stats.unsplittable + r.stats.flat > 0);
}
