#pragma once
// `refine`: Delaunay refinement of a planar straight-line graph (Ruppert's algorithm, the
// seeds' chapter 5, with Üngör's off-centres and concentric shells), on top of the `cdt`
// triangulation of impl/cdt/ (a refiner is a CDT plus insertions; ARCHITECTURE.md says why it
// shares cdt's builder rather than being a sixth independent triangulator).
//
// From the CDT of the input (cdt.h's rules: merges, drops, crossings, holes, --convex-hull), the
// domain's triangles are refined until none has an angle below options.min_angle_deg nor an
// area above options.max_area (0: unbounded):
//   - the domain's boundary edges that are no input segment (hull edges, kept by
//     --convex-hull or an input without segments) are protected like segments;
//   - a subsegment is encroached when the apex of a triangle beside it in the domain lies
//     strictly inside its diametral circle; encroached subsegments are split first, at the
//     midpoint, or, when one end existed before refinement (an input vertex or a crossing) and
//     the other did not, or one is the apex of an input angle below 60 degrees, at the power
//     of two of the distance from that end nearest the midpoint (concentric shells: splits
//     near an input vertex meet on circles around it, so they do not chase each other around
//     small angles);
//   - a bad triangle gets its circumcentre, or its off-centre when that is nearer its shortest
//     edge (the point on the edge's bisector where the new triangle's angle is just above the
//     bound), unless that point would encroach a subsegment visible from it: the encroached
//     subsegments are split instead and the triangle is tried again;
//   - a triangle whose angle below the bound is a corner between two input segments (the
//     input's own angle: no insertion can widen it) is left, counted and warned;
//   - near input angles below 60 degrees Ruppert's termination argument does not hold: the
//     splits there follow concentric shells around the apex from the first one on, and a
//     triangle whose angle below the bound is opposite a rung across such an angle is left,
//     counted and warned — its shortest edge joins points split onto two sides that meet below
//     60 degrees at an apex a (an input vertex, or the crossing of two segments; sides that
//     leave vertices within 2^-40 of each other, a cluster of segment ends ulps apart, meet at
//     each of them, and a side's direction is toward its far end, not its first piece), the angle
//     between them at a below 60 degrees too, neither at a, one at most twice as far from a as
//     the other, and the corner of its small angle at most twice the farther distance from a
//     (the rule the min-angle checker excuses, properties/check.h). Inserting there is what
//     cascades into the apex;
//     the budget below is the last guarantee of an end;
//   - a point beyond the domain's boundary splits the subsegment in the way (Ruppert's rule;
//     it happens behind a vertex at the scale of rounding from a subsegment, which does not
//     count as encroaching it, below);
//   - a bad triangle whose three corners lie within 2^-40 of their coordinates of two sides
//     not on one line (where they cross, meet, or run ulps apart) is left, counted and warned:
//     no point put there separates them (the checker has no rule of its own for these; its
//     rungs and corners excused every one measured, and one they do not is a violation);
//   - a point that cannot be placed (on a vertex, or a split whose rounded point would turn a
//     triangle over) leaves its triangle, counted and warned, and so does a bad triangle whose
//     shortest edge is below 2^-44 of its coordinates (points put there only make more such
//     triangles);
//     so does a subsegment shorter than 2^-44 of its coordinates (features a few ulps wide,
//     such as a segment ending an ulp from another, cannot be resolved in doubles), and so does
//     a vertex within 2^-40 of a subsegment's line, which does not count as encroaching it
//     (splits would follow it down to an ulp): each such pair left in the mesh is counted;
//     before refining, such a vertex on another segment (a segment ending an ulp from another,
//     or from the hull) has the subsegment bent through it instead (refine_impl.h), which
//     leaves no sliver there; during refinement too, after a split beside such a subsegment,
//     or in place of a split no rounded point can make; a bend keeps the vertex within 2^-40
//     of every side the piece belongs to;
//   - options.max_steiner bounds the points refinement adds: reaching it stops cleanly with a
//     warning, the mesh as it is (still a valid CDT of its vertices, every segment present).
// Constructed points are rounded: a split point lies within a few ulps of its segment, which
// the constraint checker's tolerance admits. Every decision of shape (bad, encroached) is
// floating point with a margin toward refining; every sign that the mesh's topology rests on
// is the kernel's (orient2d, incircle). Deterministic.

#include <cstdint>

#include "core/options.h"
#include "core/types.h"
#include "impl/cdt/cdt.h"

namespace circumspect::impl {

// What one refinement did, for the benchmark and the tests.
struct RefineStats {
  CdtStats cdt;                 // building the initial CDT
  uint64_t circumcentres = 0;   // bad triangles fixed by their circumcentre
  uint64_t offcentres = 0;      // … by their off-centre
  uint64_t splits = 0;          // subsegments split (encroached, or in place of a point)
  uint64_t corners = 0;         // bad triangles left: their small angle is between two segments
  uint64_t rungs = 0;           // bad triangles left as rungs across small input angles
  uint64_t flat = 0;            // … within 2^-40 of two segments not on one line (rounding scale)
  uint64_t unplaceable = 0;     // bad triangles left because no point could be placed
  uint64_t unsplittable = 0;    // encroached subsegments left (too short, or no valid split point)
  uint64_t ulp_apexes = 0;      // subsegments left encroached by a vertex at the scale of rounding
  uint64_t bent = 0;            // subsegments bent through such a vertex before refining
  uint64_t inward = 0;          // boundary subsegments split a few ulps inside the domain
  bool stopped = false;         // options.max_steiner reached
  double seconds = 0;           // refinement alone
};

Mesh refine(const Input& input, const Options& options);
Mesh refine(const Input& input, const Options& options, RefineStats* stats);

}  // namespace circumspect::impl
