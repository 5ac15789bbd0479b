#pragma once
// CGAL and Qhull as peers: triangulators written elsewhere, wrapped so that they can be checked,
// compared and benchmarked like ours. Both are handed the distinct input points (duplicates
// merged to their first copy, DESIGN.md) and their triangles are mapped back to input indices,
// counter-clockwise. All-collinear or fewer than three distinct points give no triangles.

#include "core/types.h"

namespace circumspect::oracle {

// CGAL::Delaunay_triangulation_2 over the Exact_predicates_inexact_constructions_kernel.
Mesh cgal_delaunay(const Input& input);

// Qhull (libqhull_r): the lower hull of the points lifted to the paraboloid ("d Qt Qbb Qc Qz").
// Qhull decides with floating-point tolerances, not exactly; on degenerate input its mesh may be
// wrong, and that is what a peer is checked for. Throws std::runtime_error when Qhull fails.
Mesh qhull_delaunay(const Input& input);

// Indices of the first copy of each distinct point, in input order (exact coordinate equality).
std::vector<uint32_t> distinct_point_indices(const std::vector<Point>& points);

}  // namespace circumspect::oracle
