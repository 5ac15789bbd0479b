// The constrained triangulator against the truth. On every input family (the PSLG families and
// the point sets, which are PSLGs without segments) at sizes 3 … 10^4, with Robust and Exact,
// carving the exterior and keeping the hull: the exact checkers certify the cdt properties and,
// when no crossing must be rounded, the constrained Delaunay subdivision equals CGAL's (such a crossing is
// split where each implementation rounds or snaps it, so there the meshes may differ, both
// correct: cgal-cdt drops a sliver cell that `cdt` keeps in "a crossing a few ulps from an
// endpoint"). Hand-made PSLGs cover the rules of impl/cdt/cdt.h one by one; with the Naive
// kernel the checkers must catch a wrong mesh.
#include <catch2/catch.hpp>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "core/error.h"
#include "fuzz/generators.h"
#include "oracle/peers/peers.h"
#include "properties/check.h"
#include "registry/registry.h"

using namespace circumspect;

namespace {

std::string summary(const std::vector<properties::Violation>& violations) {
  std::string out;
  for (std::size_t i = 0; i < violations.size() && i < 5; ++i)
    out += violations[i].property + ": " + violations[i].reason + "\n";
  return out;
}

const Implementation& cdt() {
  const Implementation* impl = find_implementation("cdt");
  REQUIRE(impl != nullptr);
  REQUIRE(impl->kind == ImplKind::cdt);
  REQUIRE(impl->expect == "cdt");
  return *impl;
}

// Certified as a cdt and the same subdivision as cgal-cdt's, for one kernel and domain rule.
void conform(const std::string& what, const Input& in, Kernel kernel, bool keep_hull) {
  Options options;
  options.kernel = kernel;
  options.keep_convex_hull = keep_hull;
  INFO("cdt --kernel " << kernel_name(kernel) << (keep_hull ? " --convex-hull" : "") << " on "
                       << what);
  Mesh mesh;
  try {
    mesh = cdt().triangulate(in, options);
  } catch (const std::exception& e) {
    FAIL("threw: " << e.what());
  }
  properties::Expect expect;
  expect.kind = properties::Expectation::cdt;
  expect.keep_convex_hull = keep_hull;
  const properties::Report report = properties::check(in, mesh, expect);
  INFO(summary(report.violations));
  REQUIRE(report.ok());
  // Crossings are split where each implementation rounds or snaps them (check.h,
  // crossing_rounded): certified above, not compared.
  if (properties::crossing_rounded(in) || properties::seed_on_constraint(in)) return;
  Mesh cgal;
  try {
    cgal = oracle::cgal_constrained_delaunay(in, keep_hull);
  } catch (const std::exception& e) {
    WARN("cgal-cdt threw on " << what << ": " << e.what() << " (not compared)");
    return;
  }
  // A crossing snapped to a vertex a few ulps away, by either: certified, not compared.
  if (!properties::crossings_are_vertices(in, mesh) ||
      !properties::crossings_are_vertices(in, cgal))
    return;
  const auto differ = properties::same_subdivision(in, mesh, cgal);
  INFO("against cgal-cdt: " << summary(differ));
  REQUIRE(differ.empty());
}

std::vector<std::pair<std::string, Input>> hand_cases() {
  return {
      {"square with a crack",
       {{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}, {3, 2}, {2, 1}, {2, 3}},
        {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}},
        {}}},
      {"two crossing diagonals", {{{0, 0}, {4, 0}, {4, 4}, {0, 4.1}}, {{0, 2}, {1, 3}}, {}}},
      {"three segments through one point",
       {{{-2, 0}, {2, 0}, {0, -2}, {0, 2}, {-2, -2}, {2, 2}}, {{0, 1}, {2, 3}, {4, 5}}, {}}},
      {"a segment through two vertices",
       {{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {0, 3}, {3, 0}}, {{0, 3}}, {}}},
      {"collinear overlapping segments",
       {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {1, 2}, {2, -2}}, {{0, 2}, {1, 3}, {0, 3}}, {}}},
      {"repeated and zero-length segments",
       {{{0, 0}, {2, 0}, {1, 2}, {1, 0.5}}, {{0, 1}, {1, 0}, {3, 3}, {1, 2}, {2, 0}}, {}}},
      {"a square hole",
       {{{0, 0}, {6, 0}, {6, 6}, {0, 6}, {2, 2}, {4, 2}, {4, 4}, {2, 4}},
        {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}},
        {{3, 3}}}},
      {"a concave domain",
       {{{0, 0}, {10, 0}, {10, 10}, {5, 2}, {0, 10}}, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}},
        {}}},
      {"a segment on the hull", {{{0, 0}, {1, 0}, {2, 0}, {1, 1}}, {{0, 2}}, {}}},
      {"a crossing a few ulps from an endpoint",
       {{{0, 0}, {1, 1}, {1, 0x1p-50}, {0x1p-50, 1}, {0.5, 0.5 + 0x1p-52}},
        {{0, 1}, {2, 3}, {2, 4}},
        {}}},
      // corpus/fuzz_cdt_differential/fuzz-apex-snap-4f2c4bc0.poly, shrunk: segments 0-1 and
      // 5-6 pass exactly through input vertex 8, where 8-9 starts. Bent at its crossing with
      // 2-3, segment 0-1 crossed a piece of 5-6 1 ulp from vertex 8, an apex beside the crossed
      // edge but an end of neither piece: the Steiner point made there was on no chain the
      // check could trace when carved (segment 5-6 missing, an edge crossing it).
      {"three segments through one vertex, one bent by a crossing",
       {{{-0.625, 0.28125}, {-0.875, -0.34375}, {0, -1}, {-1, 0}, {-0.6875, -0.1875},
         {-0.9375, -0.078125}, {-0.5625, 0.015625}, {-0.75, 0}, {-0.75, -0.03125}, {0, 1}},
        {{4, 7}, {2, 3}, {0, 1}, {5, 6}, {8, 9}},
        {}}},
      // Shrunk from a fuzz_cdt finding (corpus/fuzz_cdt/fuzz-far-induced-a442409f.poly):
      // subnormal points beside points near 5e303. A piece of 4-2, bent at a crossing near
      // 5e303, crossed segment 1-0, which 4-2 does not cross, and the induced crossing snapped
      // to the piece's end 2, 1.3e-315 from 1-0, where the tolerance is 8e-320: carved, vertex
      // 1 was in no triangle and 1-0 was missing.
      {"an induced crossing far from every end at its own scale",
       {{{-1.35807730622e-312, 0}, {0, -1.04300337117525e-309}, {-1.32624737e-315,
         -1.04300337117525e-309}, {2.7430620343968443e+303, 0}, {1, -5.486128381086095e+303},
         {0, -5.486040316308943e+303}, {0, 0}},
        {{0, 4}, {4, 2}, {1, 0}, {5, 3}, {6, 4}},
        {}}},
  };
}

}  // namespace

TEST_CASE("cdt: certified and equal to cgal-cdt on hand-made PSLGs", "[cdt]") {
  for (const auto& [what, in] : hand_cases())
    for (Kernel k : {Kernel::robust, Kernel::exact})
      for (bool keep : {false, true}) conform(what, in, k, keep);
}

TEST_CASE("cdt: only the families made to cross need rounded crossings", "[cdt]") {
  // So that the comparison above runs on every other family.
  for (const auto& family : fuzz::families()) {
    if (!family.pslg) continue;
    const bool rounded = family.name == "pslg-crossing-stars" ||
                         family.name == "pslg-near-crossing" ||
                         family.name == "pslg-nearly-parallel";
    INFO(family.name);
    CHECK(properties::crossing_rounded(family.generate(100, 1)) == rounded);
  }
}

TEST_CASE("cdt: certified and equal to cgal-cdt on every family", "[cdt]") {
  for (const auto& family : fuzz::families()) {
    const std::vector<std::size_t> sizes =
        family.pslg ? std::vector<std::size_t>{3, 4, 10, 30, 100, 1000, 10000}
                    : std::vector<std::size_t>{10, 1000};
    for (std::size_t n : sizes)
      for (uint64_t seed : {1, 2}) {
        if (n >= 1000 && seed > 1) continue;
        const Input in = family.generate(n, seed);
        const std::string what = std::string(family.name) + ", n = " + std::to_string(n) +
                                 ", seed " + std::to_string(seed);
        for (Kernel k : {Kernel::robust, Kernel::exact})
          for (bool keep : {false, true}) {
            if (n >= 1000 && k == Kernel::exact) continue;  // Robust is exact; Exact is slower
            conform(what, in, k, keep);
          }
      }
  }
}

TEST_CASE("cdt: --no-steiner makes a crossing an input error", "[cdt]") {
  Options o;
  o.allow_steiner = false;
  const Input crossing{{{0, 0}, {4, 0}, {4, 4}, {0, 4.1}}, {{0, 2}, {1, 3}}, {}};
  CHECK_THROWS_AS(cdt().triangulate(crossing, o), InputError);
  // Without a crossing the option changes nothing.
  const Input plain{{{0, 0}, {4, 0}, {4, 4}, {0, 4.1}}, {{0, 2}}, {}};
  CHECK(cdt().triangulate(plain, o).triangles == cdt().triangulate(plain, {}).triangles);
}

TEST_CASE("cdt: the naive kernel fails visibly", "[cdt][naive]") {
  Options naive;
  naive.kernel = Kernel::naive;
  int flagged = 0, threw = 0;
  properties::Expect expect;
  expect.kind = properties::Expectation::cdt;
  for (const auto& family : fuzz::families()) {
    for (std::size_t n : {100, 1000}) {
      for (uint64_t seed : {1, 2}) {
        const Input in = family.generate(n, seed);
        try {
          if (!properties::check(in, cdt().triangulate(in, naive), expect).ok()) ++flagged;
        } catch (const std::exception&) {
          ++threw;
        }
      }
    }
  }
  INFO("cdt --kernel naive: " << flagged << " meshes flagged, " << threw << " threw");
  CHECK(flagged + threw > 0);
  CHECK(flagged > 0);
}
