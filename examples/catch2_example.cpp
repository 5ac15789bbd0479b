// A Catch2 test of the example's triangulator with circumspect's matchers.
#define CATCH_CONFIG_MAIN
#include "testing/catch2.h"

#include "core/io.h"
#include "grid_triangulation.h"

using circumspect::IsDelaunayOf;
using example::Diagonals;
using example::triangulate_grid;

TEST_CASE("The grid triangulator's meshes are Delaunay, whichever the diagonals") {
  const circumspect::Input input = circumspect::read_input(EXAMPLE_DATA "/lattice.node");
  REQUIRE_THAT(triangulate_grid(input, Diagonals::rising), IsDelaunayOf(input));
  REQUIRE_THAT(triangulate_grid(input, Diagonals::alternating), IsDelaunayOf(input));
}

TEST_CASE("A mesh from another program, read from its files, is checked the same way") {
  const circumspect::Input input = circumspect::read_input(EXAMPLE_DATA "/lattice.node");
  REQUIRE_THAT(circumspect::read_mesh(EXAMPLE_DATA "/lattice-mesh"), IsDelaunayOf(input));
}

TEST_CASE("A mesh with a hole is rejected") {
  const circumspect::Input input = circumspect::read_input(EXAMPLE_DATA "/lattice.node");
  // Without the `!` this assertion fails and prints the check's violations.
  REQUIRE_THAT(triangulate_grid(input, Diagonals::skip_one_square), !IsDelaunayOf(input));
}
