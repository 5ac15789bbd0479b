// Our Delaunay triangulators against the truth. For every implementation of kind dt and each
// kernel except Naive, on every input family at sizes 0 ... 10^5: the exact checkers certify the
// dt properties and the Delaunay subdivision equals CGAL's. With the Naive kernel the same
// checkers must catch at least one wrong mesh: the framework has to be able to fail.
#include <catch2/catch.hpp>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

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

// Inputs that no family produces: 0 to 4 points in their special positions, with duplicates and
// signed zeros.
std::vector<std::pair<std::string, Input>> small_cases() {
  auto in = [](std::vector<Point> p) { return Input{std::move(p), {}, {}}; };
  return {
      {"empty", in({})},
      {"one point", in({{0.5, 0.5}})},
      {"two points", in({{0, 0}, {1, 1}})},
      {"one point twice", in({{0, 0}, {-0.0, 0.0}})},
      {"triangle", in({{0, 0}, {1, 0}, {0, 1}})},
      {"clockwise triangle", in({{0, 0}, {0, 1}, {1, 0}})},
      {"three collinear", in({{0, 0}, {2, 2}, {1, 1}})},
      {"triangle with a duplicate", in({{0, 0}, {1, 0}, {0, 0}, {0, 1}})},
      {"square (cocircular)", in({{0, 0}, {1, 0}, {1, 1}, {0, 1}})},
      {"point inside a triangle", in({{0, 0}, {4, 0}, {0, 4}, {1, 1}})},
      {"point on an edge", in({{0, 0}, {4, 0}, {0, 4}, {2, 0}})},
      {"four collinear", in({{3, 3}, {0, 0}, {1, 1}, {2, 2}})},
      {"three collinear and one off", in({{0, 0}, {1, 0}, {2, 0}, {1, -1e-300}})},
      {"signed zeros", in({{-0.0, 0.0}, {0.0, -0.0}, {0x1p-1074, 0}, {0, 0x1p-1074}, {-0x1p-1074, 0}})},
  };
}

const std::vector<std::size_t> kSizes = {1, 2, 3, 4, 5, 10, 100, 1000, 10000, 100000};

// One input, one implementation, one kernel: certified, and the same subdivision as CGAL's.
void conform(const Implementation& impl, Kernel kernel, const std::string& what, const Input& in,
             const Mesh& cgal) {
  Options options;
  options.kernel = kernel;
  INFO(impl.name << " --kernel " << (kernel == Kernel::exact ? "exact" : "robust") << " on " << what);
  Mesh mesh;
  try {
    mesh = impl.triangulate(in, options);
  } catch (const std::exception& e) {
    FAIL("threw: " << e.what());
  }
  properties::Report report = properties::check(in, mesh, {});
  INFO(summary(report.violations));
  REQUIRE(report.ok());
  std::vector<properties::Violation> differ = properties::same_subdivision(in, mesh, cgal);
  INFO("against cgal: " << summary(differ));
  REQUIRE(differ.empty());
}

void conform_everywhere(const std::string& name) {
  const Implementation* impl = find_implementation(name);
  REQUIRE(impl != nullptr);
  REQUIRE(impl->kind == ImplKind::dt);
  for (const auto& [what, in] : small_cases()) {
    Mesh cgal = oracle::cgal_delaunay(in);
    for (Kernel k : {Kernel::robust, Kernel::exact}) conform(*impl, k, what, in, cgal);
  }
  for (const auto& family : fuzz::families()) {
    if (family.pslg) continue;  // point sets only: segments are not read here
    for (std::size_t n : kSizes) {
      Input in = family.generate(n, 11);
      std::string what = std::string(family.name) + ", n = " + std::to_string(n);
      Mesh cgal = oracle::cgal_delaunay(in);
      for (Kernel k : {Kernel::robust, Kernel::exact}) conform(*impl, k, what, in, cgal);
    }
  }
}

// Same input, same mesh: triangle for triangle, in the same order.
void deterministic(const std::string& name) {
  const Implementation* impl = find_implementation(name);
  REQUIRE(impl != nullptr);
  for (const char* family : {"uniform", "grid-duplicates", "mixture"}) {
    Input in = fuzz::find_family(family)->generate(20000, 5);
    Mesh a = impl->triangulate(in, {}), b = impl->triangulate(in, {});
    INFO(name << " on " << family);
    CHECK(a.triangles == b.triangles);
  }
}

// Near-degenerate inputs on which plain double predicates go wrong. The Naive kernel must make
// at least one of them fail visibly: a mesh the checkers flag (or, at worst, an exception).
// Nothing here may hang or crash.
void naive_fails_visibly(const std::string& name) {
  const Implementation* impl = find_implementation(name);
  REQUIRE(impl != nullptr);
  Options naive;
  naive.kernel = Kernel::naive;
  int flagged = 0, threw = 0;
  for (const char* family : {"kettner", "rounded-circle", "clusters", "grid-rotated", "mixture"}) {
    for (std::size_t n : {100, 1000, 10000}) {
      for (uint64_t seed : {1, 2, 3}) {
        Input in = fuzz::find_family(family)->generate(n, seed);
        try {
          if (!properties::check(in, impl->triangulate(in, naive), {}).ok()) ++flagged;
        } catch (const std::exception&) {
          ++threw;
        }
      }
    }
  }
  INFO(name << " --kernel naive: " << flagged << " meshes flagged, " << threw << " threw");
  CHECK(flagged > 0);
}

}  // namespace

#define CIRCUMSPECT_DT_TESTS(NAME)                                                               \
  TEST_CASE(NAME ": certified and equal to CGAL on every family, robust and exact", "[dt]") {   \
    conform_everywhere(NAME);                                                                    \
  }                                                                                              \
  TEST_CASE(NAME ": deterministic", "[dt]") { deterministic(NAME); }                             \
  TEST_CASE(NAME ": the naive kernel fails visibly", "[dt][naive]") { naive_fails_visibly(NAME); }

CIRCUMSPECT_DT_TESTS("bowyer-watson")
CIRCUMSPECT_DT_TESTS("dnc")
CIRCUMSPECT_DT_TESTS("flip")
CIRCUMSPECT_DT_TESTS("sweep")
CIRCUMSPECT_DT_TESTS("lift")

TEST_CASE("every dt implementation of ours is tested here", "[dt]") {
  int ours = 0;
  for (const auto& impl : implementations())
    if (impl.kind == ImplKind::dt) ++ours;
  CHECK(ours == 5);
}
