#pragma once
// `cdt`: the constrained Delaunay triangulation of a planar straight-line graph (points,
// segments, holes), built from its own incremental Delaunay triangulation: points inserted one
// at a time by Lawson flips in a biased randomized order, then each segment forced in by
// flipping the edges it crosses (Sloan's swap, the seeds' algorithms 4.1–4.3), then every
// unconstrained edge made locally Delaunay again, then the holes and the exterior eaten
// (Triangle's virus).
// Triangles with three vertices and three neighbour links, ghost triangles outside the hull.
//
// The rules (ARCHITECTURE.md, "Constrained triangulation"):
//   - Duplicate points merge to the lowest input index; fewer than three distinct points or all
//     collinear give no triangles (and no segments).
//   - A segment is inserted exactly: one that passes through a vertex is split there (so
//     collinear overlapping segments merge into one chain); a zero-length segment and a repeated
//     one are dropped, and options.warn says so.
//   - Two segments that cross (their interiors meet in one point) are split at a Steiner point:
//     the exact intersection rounded to the nearest double per coordinate (the kernel's
//     `intersection`, the only inexact step), appended to the mesh's vertices. The pieces are
//     not exactly on the original segments, so a piece can cross a third segment that the
//     original did not (a near-crossing bent across by the rounding): that crossing is taken at
//     the nearest end of the two pieces (it lies within a few ulps of both), and options.warn
//     names it. So is a second crossing of two pieces of a pair that has crossed already (two
//     straight segments cross once; pieces bent past each other by rounding would otherwise
//     cross again and again): at most one Steiner point per crossing pair. So is the crossing
//     of a segment with one on the line of a segment it has crossed (collinear segments are
//     crossed at one exact point, which pieces bent differently would round apart). With
//     options.allow_steiner false, the first crossing is an InputError naming both segments.
//     When a rounded point lands exactly on a vertex, that vertex is used (no new point); when
//     it is within 4 ulps (in both coordinates) of an end of either segment, that end is taken
//     as the crossing and the other segment bends through it, with a warning (a Steiner point a
//     few ulps from a vertex would only make slivers; CGAL's cgal-cdt snaps such crossings too).
//   - Holes: every triangle reachable from the triangle holding a hole seed without crossing a
//     constraint is removed; so is everything reachable from outside the hull, unless
//     options.keep_convex_hull or the input has no segments. A seed outside the hull removes
//     nothing; a seed on an edge or a vertex starts from one triangle that holds it.
//   - mesh.segments lists every constrained (sub)segment that borders a kept triangle.
//   - Every sign is the kernel's; every loop has a step budget, and running out (or finding a
//     structure an exact kernel cannot produce) throws std::runtime_error naming the loop.

#include <cstdint>

#include "core/options.h"
#include "core/types.h"

namespace circumspect::impl {

Mesh cdt(const Input& input, const Options& options);

// What one run did, for the benchmark and the tests.
struct CdtStats {
  uint64_t points = 0;         // distinct input points
  uint64_t segments = 0;       // input segments inserted (after dropping)
  uint64_t dropped = 0;        // zero-length and repeated segments dropped
  uint64_t steiner = 0;        // Steiner points made at crossings of the input segments
  uint64_t snapped = 0;        // crossings taken at an end of a piece instead (see above)
  uint64_t induced = 0;        // of which at crossings the input segments do not have
  uint64_t point_flips = 0;    // Lawson flips while inserting points
  uint64_t locate_steps = 0;   // triangles visited by point location (input and Steiner points)
  uint64_t segment_flips = 0;  // flips forcing segments in and restoring the CDT
  uint64_t eaten = 0;          // triangles removed (holes, exterior)
  double point_seconds = 0;    // sort and point insertion
  double segment_seconds = 0;  // segments, holes and the output
};

Mesh cdt(const Input& input, const Options& options, CdtStats* stats);

}  // namespace circumspect::impl
