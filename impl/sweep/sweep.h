#pragma once
// `sweep`: A sweep triangulator (see sweep.cpp for which method and why).
//
// DESIGN.md's rules hold: duplicates merged (the mesh names the first copy), fewer than three
// distinct points or all collinear give no triangles, cocircular points any Delaunay
// triangulation; options.kernel chooses the predicates/ kernel, the only arithmetic it uses.
// Throws std::runtime_error when a step budget runs out (a finding, never a hang).

#include "core/options.h"
#include "core/types.h"

namespace circumspect::impl {

Mesh sweep(const Input& input, const Options& options);

}  // namespace circumspect::impl
