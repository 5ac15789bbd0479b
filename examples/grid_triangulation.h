#pragma once
// The example's own triangulator, standing in for the user's code under test: it triangulates
// the points of a full integer lattice by splitting each unit square along a diagonal.

#include "core/types.h"

namespace example {

// Which diagonal each unit square gets. Every choice is a Delaunay triangulation (a square's
// corners are cocircular); `skip_one_square` leaves a hole, a bug the checkers must find.
enum class Diagonals { rising, alternating, skip_one_square };

// std::invalid_argument unless the points are exactly the lattice {x0..x1} × {y0..y1} of
// integers, each once (in any order).
circumspect::Mesh triangulate_grid(const circumspect::Input& input, Diagonals diagonals);

}  // namespace example
