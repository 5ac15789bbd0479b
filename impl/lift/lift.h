#pragma once
// `lift`: Lifting: each point goes to (x, y, x² + y²) and the lower convex hull of the lifted points, built
// by our own 3D hull with the exact lifted orient3d, is the Delaunay triangulation.
//
// DESIGN.md's rules hold: duplicates merged (the mesh names the first copy), fewer than three
// distinct points or all collinear give no triangles, cocircular points any Delaunay
// triangulation; options.kernel chooses the predicates/ kernel, the only arithmetic it uses.
// Throws std::runtime_error when a step budget runs out (a finding, never a hang).

#include "core/options.h"
#include "core/types.h"

namespace circumspect::impl {

Mesh lift(const Input& input, const Options& options);

}  // namespace circumspect::impl
