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
// segment is present whole or as a chain of collinear subsegments.
// When that exact walk does not reach b, the segment may have been split at a crossing: its
// pieces end at a Steiner point, the crossing rounded to doubles, and are not exactly on it. A
// bounded depth-first search (constraints.cpp) then looks for a chain a = v0 … vk = b of mesh
// edges moving strictly toward b ((v_{i+1} - v_i)·(b - a) > 0) whose inner vertices are on
// [a, b] or within tolerance of it (oracle::within_tolerance; kToleranceText), with a Steiner
// point among them whenever one is off it, or else only input vertices off it that lie within
// tolerance of another input segment not on its line (a crossing taken at a segment's end).
// Such a chain's segment and off-segment vertices are recorded in ctx.chains
// (tolerance_segments, tolerance_vertices) and a note says so.
// Piecewise: a segment only partly in the domain (crossing segments whose cells are kept while
// the rest is carved away or in a hole) may jump a gap from the vertex where its chain stops to
// the nearest used vertex further along it that is on it or within tolerance of it (or to b).
// The gap is allowed only when the straight [v, w] meets no triangle's interior (exact): it then
// lies in a hole or the carved exterior, regions that `domain` certifies; its ends are mesh
// vertices on the segment or within the same tolerance. A note counts such segments.
// Both searches let a chain overshoot an end by at most T: a crossing a few ulps from a
// segment's end is taken at the other segment's end u, whose projection may lie before a's or
// past b's (then u is within T of that end). The first move may go back to such a u near a and
// the last vertex before b may be such a u near b, joined to b by an edge or a passable gap;
// every other move is strictly toward b.
// A chain's edges go into ctx.chains. Otherwise the segment is missing, and the edge crossing it
// is named. The chains are the one notion of "an edge on an input segment": domain's boundary
// and flood, constrained-delaunay's exemption and its global witness's visibility all use them.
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
