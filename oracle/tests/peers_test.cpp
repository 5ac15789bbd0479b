// The peers (CGAL, Qhull) on every input family, certified by the checkers: their meshes must be
// Delaunay triangulations of the input (dt) and have the same Delaunay subdivision as each other.
// This tests the adapters (index mapping, duplicates, collinear input) and, through them, shows
// the checkers accept correct meshes of degenerate input at sizes 10 ... 10^5.
#include <catch2/catch.hpp>

#include <string>
#include <string_view>

#include "core/io.h"
#include "fuzz/generators.h"
#include "oracle/peers/peers.h"
#include "properties/check.h"

using namespace circumspect;

namespace {

std::string summary(const properties::Report& report) {
  std::string out;
  for (std::size_t i = 0; i < report.violations.size() && i < 5; ++i)
    out += report.violations[i].property + ": " + report.violations[i].reason + "\n";
  return out;
}

void require_delaunay(const char* peer, const fuzz::Family& family, std::size_t n, const Input& in,
                      const Mesh& mesh) {
  properties::Report report = properties::check(in, mesh, {});
  INFO(peer << " on " << family.name << ", n = " << n << "\n" << summary(report));
  REQUIRE(report.ok());
}

}  // namespace

// Qhull decides with floating-point tolerances. On these families its meshes are right; on the
// others (ulp grids, rounded circles, clusters a few ulps wide, extreme and mixed magnitudes) it
// throws a precision error, drops points as coplanar, or returns non-Delaunay triangles, and
// those outcomes are printed (WARN), not required: they are Qhull's, and the checkers' job is to
// catch them (see the regression below).
namespace {
bool qhull_is_reliable_on(std::string_view family) {
  for (std::string_view f : {"uniform", "grid", "grid-rotated", "grid-duplicates", "lattice-circle",
                             "nested-circles", "rectangles", "collinear", "collinear-hull",
                             "exact-lines", "large-offset", "convex", "mixture"})
    if (f == family) return true;
  return false;
}
}  // namespace

TEST_CASE("cgal and qhull meshes of every family are certified Delaunay", "[peers]") {
  for (const auto& family : fuzz::families()) {
    if (family.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : {10, 100, 1000, 10000}) {
      Input in = family.generate(n, 3);
      Mesh cgal = oracle::cgal_delaunay(in);
      require_delaunay("cgal", family, n, in, cgal);
      if (!qhull_is_reliable_on(family.name)) {
        std::string outcome;
        try {
          properties::Report r = properties::check(in, oracle::qhull_delaunay(in), {});
          outcome = r.ok() ? "certified" : "flagged: " + summary(r);
        } catch (const std::exception& e) {
          outcome = std::string("threw: ") + e.what();
        }
        WARN("qhull on " << family.name << ", n = " << n << ": " << outcome.substr(0, 160));
        continue;
      }
      Mesh qhull = oracle::qhull_delaunay(in);
      require_delaunay("qhull", family, n, in, qhull);
      auto differ = properties::same_subdivision(in, cgal, qhull);
      INFO(family.name << ", n = " << n << (differ.empty() ? "" : ": " + differ[0].reason));
      REQUIRE(differ.empty());
    }
  }
}

TEST_CASE("regression: Qhull's non-Delaunay mesh of ten rounded circle points is flagged",
          "[peers]") {
  // corpus/findings/qhull-rounded-circle-10*: the input and the mesh Qhull 2020.2 made of it.
  std::string base = std::string(CIRCUMSPECT_SOURCE_DIR) + "/corpus/findings/qhull-rounded-circle-10";
  Input in = read_input(base + ".node");
  properties::Report report = properties::check(in, read_mesh(base + "-mesh"), {});
  REQUIRE_FALSE(report.ok());
  CHECK(report.violations[0].property == "delaunay");
  CHECK(properties::check(in, oracle::cgal_delaunay(in), {}).ok());
}

TEST_CASE("cgal meshes of every family at 10^5 points are certified Delaunay", "[peers][large]") {
  for (const auto& family : fuzz::families()) {
    if (family.pslg) continue;  // point sets only: segments are not read here
    Input in = family.generate(100000, 4);
    require_delaunay("cgal", family, 100000, in, oracle::cgal_delaunay(in));
  }
}

TEST_CASE("peers follow the degenerate-input rules", "[peers]") {
  // Duplicates: only first copies are referenced.
  Input dup{{{0, 0}, {1, 0}, {0, 1}, {1, 0}, {0, 0}}, {}, {}};
  for (const Mesh& m : {oracle::cgal_delaunay(dup), oracle::qhull_delaunay(dup)}) {
    REQUIRE(m.triangles.size() == 1);
    for (uint32_t v : m.triangles[0]) CHECK(v <= 2);
    CHECK(m.vertices == dup.points);
  }
  // All collinear, and fewer than three distinct points: no triangles, no error.
  Input line{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {}, {}};
  Input two{{{5, 5}, {5, 5}, {6, 5}}, {}, {}};
  for (const Input* in : {&line, &two}) {
    CHECK(oracle::cgal_delaunay(*in).triangles.empty());
    CHECK(oracle::qhull_delaunay(*in).triangles.empty());
  }
}

TEST_CASE("cgal-cdt keeps constraints and removes holes and the outside", "[peers]") {
  // A square with a square hole; a hole seed at the centre.
  Input in;
  in.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}};
  in.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  in.holes = {{2, 2}};
  Mesh m = oracle::cgal_constrained_delaunay(in, false);
  properties::Report report = properties::check(in, m, {properties::Expectation::cdt});
  INFO(summary(report));
  CHECK(report.ok());
  CHECK(m.triangles.size() == 8);  // the ring between the squares
  Input no_seed = in;
  no_seed.holes.clear();
  CHECK(oracle::cgal_constrained_delaunay(no_seed, false).triangles.size() == 10);
  // A concave L: the outside pocket is removed unless the convex hull is kept.
  Input ell;
  ell.points = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  ell.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 0}};
  CHECK(oracle::cgal_constrained_delaunay(ell, false).triangles.size() == 4);
  CHECK(oracle::cgal_constrained_delaunay(ell, true).triangles.size() == 5);
  // Refinement adds Steiner points and meets its angle bound.
  Mesh q = oracle::cgal_mesh(in, 25, 0);
  CHECK(q.vertices.size() > in.points.size());
  properties::Report quality =
      properties::check(in, q, {properties::Expectation::quality, 20.7, 0});
  INFO(summary(quality));
  CHECK(quality.ok());
}
