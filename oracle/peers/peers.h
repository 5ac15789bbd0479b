#pragma once
// CGAL and Qhull as peers: triangulators written elsewhere, wrapped so that they can be checked,
// compared and benchmarked like ours. Both are handed the distinct input points (duplicates
// merged to their first copy, DESIGN.md) and their triangles are mapped back to input indices,
// counter-clockwise. All-collinear or fewer than three distinct points give no triangles.

#include "core/types.h"

namespace circumspect::oracle {

// CGAL::Delaunay_triangulation_2 over the Exact_predicates_inexact_constructions_kernel.
Mesh cgal_delaunay(const Input& input);

// Qhull (libqhull_r): the lower hull of the points lifted to the paraboloid ("d Qt Qc Qz", on the points centred and scaled
// into [-1, 1] by a power of two).
// Qhull decides with floating-point tolerances, not exactly; on degenerate input its mesh may be
// wrong, and that is what a peer is checked for. Throws std::runtime_error when Qhull fails.
Mesh qhull_delaunay(const Input& input);

// CGAL::Constrained_Delaunay_triangulation_2 (Epick, Exact_predicates_tag: crossing constraints
// are accepted and split at rounded intersection points, which become Steiner vertices). The
// triangles reachable from a hole seed, or from the outside, without crossing a constraint are
// removed unless keep_convex_hull; an input with no segments keeps its convex hull.
Mesh cgal_constrained_delaunay(const Input& input, bool keep_convex_hull);

// CGAL::Delaunay_mesher_2 on that constrained triangulation, with the shape bound
// sin²(min_angle_deg) and, when max_area > 0, an edge-length bound sqrt(4·max_area/√3), the
// longest edge for which every triangle's area is at most max_area (CGAL bounds edges, not areas).
Mesh cgal_mesh(const Input& input, double min_angle_deg, double max_area);

// Indices of the first copy of each distinct point, in input order (exact coordinate equality).
std::vector<uint32_t> distinct_point_indices(const std::vector<Point>& points);
// For each point, the index of its first copy (itself when it is the first).
std::vector<uint32_t> first_copies(const std::vector<Point>& points);

}  // namespace circumspect::oracle
