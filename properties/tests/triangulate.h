#pragma once
// Test-only triangulators for building correct (and deliberately non-Delaunay) meshes of larger
// inputs. Built on the oracle's exact predicates only: never predicates/ or impl/, so the code
// under test and the code that builds its fixtures share nothing but the oracle.

#include <cstdint>
#include <vector>

#include "core/types.h"

namespace circumspect::test {

// A triangulation of the convex hull of the distinct points (first copies), by lexicographic
// insertion: each new point is joined to every hull edge it sees strictly. Valid, usually not
// Delaunay. Empty when the points are collinear or fewer than three.
std::vector<Triangle> sweep_triangulation(const std::vector<Point>& points);

// Lawson's edge flips until every edge is locally Delaunay (exact incircle > 0 flips; exactly
// cocircular quadruples are left as they are).
void make_delaunay(const std::vector<Point>& points, std::vector<Triangle>& triangles);

// The same, never flipping an edge listed in `fixed` (edges of the triangulation, either
// direction): Lawson's flips with fixed edges end in the constrained Delaunay triangulation of
// those edges.
void make_constrained_delaunay(const std::vector<Point>& points, std::vector<Triangle>& triangles,
                               const std::vector<Segment>& fixed);

// A (cols+1) × (rows+1) grid of unit cells, each point moved by up to `jitter` (< 0.2) in x and
// y (boundary points only along the boundary, so the hull is the rectangle); each cell is split by
// the diagonal that passes the incircle test, which (for such small jitter) makes the whole
// triangulation Delaunay. Returns the mesh (vertices = points).
Mesh jittered_grid(uint32_t cols, uint32_t rows, double jitter, uint64_t seed);

// Input and mesh in one: the mesh's vertices are the input points.
Mesh mesh_of(const std::vector<Point>& points, std::vector<Triangle> triangles);

}  // namespace circumspect::test
