#pragma once
// Internal: tracing input segments through a manifold mesh.

#include <string>
#include <vector>

#include "properties/context.h"

namespace circumspect::properties::detail {

struct MissingSegment {
  uint32_t segment;
  std::vector<uint32_t> triangles, vertices;
  std::string reason;
};

// Walks every input segment (a, b) from a: each step takes the neighbour w of the current vertex
// that is exactly collinear with a, b and strictly nearer b along the line (in a valid mesh at
// most one such neighbour exists: two would mean overlapping edges). Reaching b means the
// segment is present whole or as a chain of collinear subsegments; its edges go into
// ctx.chains. Otherwise the segment is missing, and the edge crossing it is named.
// A segment that meets no triangle's interior lies in a hole (or outside the covered region)
// and is not required (DESIGN.md: hole triangles are removed, with whatever they contained).
// Requires level manifold. Fills ctx.chains once (local numbers); returns the missing segments
// (original numbers).
std::vector<MissingSegment> trace_constraints(Context& ctx);

// ctx.chains, tracing first if no one has yet.
const ConstraintChains& chains_of(Context& ctx);

// Exact: the closed segment [p, q] meets the interior of some triangle of the mesh.
bool touches_interior(const Context& ctx, const Point& p, const Point& q);

}  // namespace circumspect::properties::detail
