#pragma once
// Brute-force Delaunay subdivision for small inputs (up to ~60 points): the definition itself,
// with nothing but the exact predicates of exact.h. Independent of every triangulator and of
// the checkers in properties/, so it can witness both.
//
// A Delaunay region is the convex polygon of a maximal set S of cocircular input points whose
// circle has no input point strictly inside. Every triple of distinct points in S is
// non-collinear (three points of a circle never are), so each region is found exactly once from
// the triple of its three least indices: for every non-collinear triple i < j < k whose circle
// is empty, S is the triple plus every point on the circle, and the triple is kept only if no
// point of S has an index below k other than i and j. O(n^4) predicates in the worst case.

#include <cstdint>
#include <vector>

#include "core/types.h"

namespace circumspect::oracle {

// The Delaunay regions of the distinct points. Duplicates are merged onto their first copy
// (only first copies appear). Each region lists its vertex indices counter-clockwise, starting
// at its least index; regions are sorted. Empty when fewer than three distinct points or all
// collinear.
std::vector<std::vector<uint32_t>> brute_force_delaunay_regions(const std::vector<Point>& points);

// A Delaunay triangulation: each region fanned from its first vertex (counter-clockwise).
std::vector<Triangle> fan_triangulate(const std::vector<std::vector<uint32_t>>& regions);

}  // namespace circumspect::oracle
