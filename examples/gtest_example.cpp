// A GoogleTest test of the example's triangulator, calling circumspect's checkers directly.
#include <gtest/gtest.h>

#include "core/io.h"
#include "grid_triangulation.h"
#include "properties/check.h"
#include "registry/registry.h"

namespace {

using circumspect::properties::check;
using circumspect::properties::describe;
using example::Diagonals;
using example::triangulate_grid;

const circumspect::Input& lattice() {
  static const circumspect::Input input = circumspect::read_input(EXAMPLE_DATA "/lattice.node");
  return input;
}

TEST(GridTriangulation, IsDelaunay) {
  for (Diagonals diagonals : {Diagonals::rising, Diagonals::alternating}) {
    const auto report = check(lattice(), triangulate_grid(lattice(), diagonals), {});
    for (const auto& violation : report.violations) ADD_FAILURE() << describe(violation);
    EXPECT_TRUE(report.ok());
  }
}

TEST(GridTriangulation, TheDiagonalsDoNotChangeTheDelaunaySubdivision) {
  // Merged across cocircular edges, both meshes are the lattice's unit squares.
  EXPECT_TRUE(circumspect::properties::same_subdivision(
                  lattice(), triangulate_grid(lattice(), Diagonals::rising),
                  triangulate_grid(lattice(), Diagonals::alternating))
                  .empty());
}

TEST(GridTriangulation, HasTheSubdivisionOfAReferenceTriangulator) {
  const circumspect::Implementation* reference = circumspect::find_implementation("dnc");
  ASSERT_NE(reference, nullptr);
  const circumspect::Mesh expected = reference->triangulate(lattice(), {});
  for (const auto& violation : circumspect::properties::same_subdivision(
           lattice(), expected, triangulate_grid(lattice(), Diagonals::alternating)))
    ADD_FAILURE() << describe(violation);
}

TEST(GridTriangulation, TheCheckersFindAHole) {
  const auto report =
      check(lattice(), triangulate_grid(lattice(), Diagonals::skip_one_square), {});
  ASSERT_FALSE(report.ok());
  // Every interior square is in the hull: the missing one is a gap that `valid` reports.
  EXPECT_EQ(report.violations.front().property, "valid") << describe(report.violations.front());
}

}  // namespace
