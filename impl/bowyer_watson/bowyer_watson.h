#pragma once
// `bowyer-watson`: Incremental Bowyer-Watson insertion in a spatially coherent (BRIO) order: walk from the last
// triangle, carve the cavity of triangles whose circumcircle holds the point (exact), re-link it as
// a star. Triangles with neighbour links; ghost triangles outside the hull, no super triangle.
//
// DESIGN.md's rules hold: duplicates merged (the mesh names the first copy), fewer than three
// distinct points or all collinear give no triangles, cocircular points any Delaunay
// triangulation; options.kernel chooses the predicates/ kernel, the only arithmetic it uses.
// Throws std::runtime_error when a step budget runs out (a finding, never a hang).

#include "core/options.h"
#include "core/types.h"

namespace circumspect::impl {

Mesh bowyer_watson(const Input& input, const Options& options);

}  // namespace circumspect::impl
