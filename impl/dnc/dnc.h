#pragma once
// `dnc`: Guibas and Stolfi's divide and conquer on the quad-edge structure, with cuts alternating
// between vertical and horizontal (Dwyer): order the points along a quadtree, cut lexicographically
// down to two or three points, merge with the rising bubble choosing candidates by exact incircle.
// The algorithm and its handling of degenerate input are described in dnc_impl.h.
//
// DESIGN.md's rules hold: duplicates merged (the mesh names the first copy), fewer than three
// distinct points or all collinear give no triangles, cocircular points any Delaunay
// triangulation; options.kernel chooses the predicates/ kernel, the only arithmetic it uses.
// Throws std::runtime_error when a step budget runs out (a finding, never a hang).

#include "core/options.h"
#include "core/types.h"

namespace circumspect::impl {

Mesh dnc(const Input& input, const Options& options);

}  // namespace circumspect::impl
