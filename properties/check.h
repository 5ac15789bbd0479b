#pragma once
// Property checkers that certify any mesh of an input (DESIGN.md, "Properties").
//
// They trust nothing but the triangle list: every adjacency (edges, neighbours, vertex fans,
// boundary) is derived here, and every geometric decision is exact (oracle/). A checker that
// cannot run meaningfully because an earlier layer failed is skipped, and the report says so.
//
// Layers, in order:
//   1. indices   every triangle index in range, no vertex repeated inside a triangle, every
//                used coordinate finite. On failure no adjacency can be built: only `vertices`
//                (and the per-triangle min-angle/max-area over in-range triangles) still run.
//   2. structure every triangle strictly counter-clockwise, no repeated triangle, every directed
//                edge used once, every edge in at most two triangles, every vertex link one fan.
//                On failure the checks that need a manifold (euler, hull, delaunay,
//                constrained-delaunay, constraints, domain) are skipped.
//   3. covering  the boundary cycles satisfy valid.cpp's covering argument (no overlap). On
//                failure `domain`, which reasons about the covered region, is skipped.
//   4. the rest  each selected property.
//
// Cost: O(n log n) time and flat arrays (about 350 bytes a vertex at peak). The mesh is
// renumbered internally along a space-filling curve (local_mesh.h), so the cost does not
// depend on how the triangulator numbered vertices or ordered triangles; reports use the
// caller's numbers.
//
// Property names (exact strings, as CLI.md prints them): valid, vertices, euler, hull, delaunay,
// constrained-delaunay, constraints, domain, min-angle, max-area, same-subdivision.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"

namespace circumspect::properties {

struct Violation {
  std::string property;             // one of the names above
  std::vector<uint32_t> triangles;  // indices into mesh.triangles
  std::vector<uint32_t> vertices;   // indices into mesh.vertices
  std::string reason;               // one line
};

// dt          Delaunay triangulation of the points (segments and holes are ignored).
// cdt         constrained Delaunay triangulation of the PSLG; Steiner points only where two
//             input segments cross: within tolerance T of two input segments not on one line
//             (T below), used by a triangle (or inside a hole, as an input point may be).
// conforming  every segment present as a chain of subsegments, Steiner points allowed, every
//             edge (constraint edges included) locally Delaunay.
// quality     conforming in shape, constrained Delaunay, plus min-angle/max-area bounds.
enum class Expectation { dt, cdt, conforming, quality };

struct Expect {
  Expectation kind = Expectation::dt;
  double min_angle_deg = 0;  // 0 = no bound; otherwise 0 < bound < 180 (excuses: check())
  double max_area = 0;       // 0 = no bound
  // PSLGs (as core/options.h): by default, as Triangle without -c, the domain excludes what is
  // reachable from the outside without crossing a segment; with keep_convex_hull it is the whole
  // convex hull. Either way holes are removed, and an input without segments keeps its hull.
  bool keep_convex_hull = false;
  // The number of the first vertex and triangle in the user's files; every index in a
  // violation's reason text is shown in that numbering (the triangles/vertices vectors stay
  // 0-based, as in Mesh). Input point indices are vertex numbers too (a mesh's first vertices
  // are the input points), and input segment and hole indices are shown in the same base, as
  // the .poly numbers its records. Counts, winding numbers, angles and areas are not indices.
  // 0 or 1 in practice (core::read_mesh reports the .node's); any value is accepted.
  unsigned index_base = 0;
};

struct Report {
  std::vector<std::string> checked;  // properties that ran, in order
  std::vector<std::string> skipped;  // "PROPERTY: why it did not run"
  std::vector<Violation> violations;
  // "PROPERTY: how a verdict was reached", for the CLI to print: which vertices the tolerance
  // admitted and on which segments (vertices, constraints), and whether constrained-delaunay
  // also ran its global witness. Informational: a note is never a violation.
  std::vector<std::string> notes;
  bool ok() const { return violations.empty(); }
};

// One line, as `circumspect check` prints a violation:
// "PROPERTY: triangles 3,4 vertices 7: reason", the lists shown from `index_base` (Expect's,
// which the reason already uses).
std::string describe(const Violation& violation, unsigned index_base = 0);

// Runs the properties `expect` selects:
//   dt         valid, vertices, euler, hull, delaunay
//   cdt        valid, vertices, euler, constraints, domain, constrained-delaunay
//   conforming valid, vertices, euler, constraints, domain, delaunay
//   quality    valid, vertices, euler, constraints, domain, constrained-delaunay
// and min-angle / max-area whenever their bound is given (nonzero), whatever the kind.
// constrained-delaunay (cdt, quality) is the local test (every edge off the constraint chains
// locally Delaunay) and, when V·T <= kGlobalWitnessPairs (V mesh vertices, T triangles) and the
// mesh is an embedding, also constrained_delaunay_global below; a note says which ran.
//
// THE TOLERANCE. Steiner points at crossings are constructed (the intersection rounded to
// doubles), so the checks that involve them allow one stated tolerance, defined once in
// oracle/exact_extra.h (within_tolerance, kToleranceText): p is within tolerance of the closed
// segment [a, b] when its distance to it is at most T = 2^-40·M + 2^-1060, M the largest
// |coordinate| among a, b and p (about 4000 ulps of M: rounding and a few levels of bending;
// the absolute term covers subnormals), decided exactly. It is used by
//   vertices     (cdt) a Steiner point must be within T of two input segments not on one line;
//   constraints  a segment whose exact chain is missing may be a chain of mesh edges moving
//                strictly toward its end through vertices within T of it, one of them a Steiner
//                point (a piece bent at a crossing may also pass input vertices within T);
//   domain, constrained-delaunay  through those chains (the edges on input segments);
//   same-subdivision  Steiner points of the two meshes within T of each other are one point;
//   min-angle    the ends of a rung, and of a corner's edges, (below) lie on their segments
//                exactly or within T.
// Every other decision is exact with no tolerance. Apart from those ends (any mesh vertex),
// only Steiner vertices are tested against the tolerance, and only against segments whose
// bounding box (widened) holds them.
//
// MIN-ANGLE NEAR SMALL INPUT ANGLES. Near an input angle below 60° Ruppert-style refinement
// cannot promise the bound, so the refiner leaves some skinny triangles there and min-angle
// excuses exactly those, by this rule (the refiner's and the checker's, shared):
//   A triangle with an angle below the bound at corner r is excused when the edge (p, q)
//   opposite r is a rung across a small input angle: there are two input segments
//   s1 = [a, x1] and s2 = [a, x2] with the common input endpoint a (input point indices after
//   merging duplicates: the same location), meeting at a at an angle strictly below 60 degrees
//   (exact, AngleBound compare of the angle x1 a x2 against 60), such that p lies on s1 and q
//   on s2 (exactly or within the tolerance T above: refinement split points are rounded),
//   p != a, q != a (locations), and the rung is local: the larger of |ap|, |aq| is at most
//   twice the smaller (exact: |ap|² <= 4|aq|² and |aq|² <= 4|ap|²). Both orientations (p on
//   s2, q on s1) are the same rung.
// Two more clauses, as impl/cdt/refine.h applies the rule:
//   - the apex may also be where two segments cross (or one ends on the other): a used mesh
//     vertex a within T of both, which are not on one line; x1 and x2 are then the ends of s1
//     and s2 on the sides of p and q (the end e with (p - a)·(e - a) > 0, exact; none when
//     both or neither), so the angle is the one the rung spans, not its supplement;
//   - the corner r is near the apex: |ar| is at most twice the larger of |ap|, |aq| (exact).
// And a corner needs no rung when it is the PSLG's own: a corner r below the bound is excused
// when both triangle edges at r, (r, p) and (r, q), are constraint edges (the traced chains
// that domain uses; they exist when the mesh is a manifold) on two different input segments not
// on one line, an edge being on segment s when both its ends lie on s or within T of it. No
// insertion can widen that angle: no 60° test and no ratio test. A triangle that a rung
// excuses counts as a rung; the others excused as corners are counted in a note of their own
// ("min-angle: N triangles below the bound are excused as corners between two input segments
// at input vertex 0 and crossings of segments at vertex 9 (T = …)").
// And a triangle needs no rung when the input itself has a feature below the tolerance there:
// a corner r below the bound is excused when the edge (p, q) opposite it joins two input points
// at different locations within T of each other (|pq| <= T with M the larger |coordinate| of
// p and q, exact; the vertices must be the input's, not Steiner points put there). No
// refinement in doubles resolves such a pair (the bundles of segments whose ends are ulps apart,
// pslg-nearly-parallel): every triangle that sees it from afar is a needle. Counted in a note
// of its own ("… excused as facing an edge between two input points within T of each other (a
// feature of the input at the scale of rounding) at input vertices 3, 17 (T = …)").
// Precisely: one excused corner excuses the triangle (its other corners may be below the bound
// too: at |ap| = 2|aq| and 20°, the corner at p is about 17.9°); an undecided corner (within
// 2^-300 of the bound) is excused by the same rule; two segments along one ray (0°: overlapping
// input) make no wedge, and an angle whose comparison with 60° is undecided is not strictly
// below it. The excuse applies only where segments count (every kind but dt) and there are some:
// the input's, and for conforming and quality also the hull edges that check() adds as
// segments (check.cpp), so a hull corner below 60° is a small input angle too. Each excused
// triangle is counted in a note ("min-angle: N triangles below the bound are excused as rungs
// across input angles below 60° at input vertices 3, 17 and crossings of segments at vertices
// 52 (T = …)"), never a violation; a triangle below the bound that is not excused is a
// violation, with the same reason as ever. The cost is nothing until a triangle needs an
// excuse, then a segment index once and a few exact tests per such triangle (quality.cpp).
// Each property reports at most 100 violations, then one summary violation counting the rest.
// std::invalid_argument for a bound out of range (min-angle outside (0, 180), max-area < 0).
Report check(const Input& input, const Mesh& mesh, const Expect& expect);

// Brute-force empty-circle check, O(triangles × vertices): every distinct input point and every
// used mesh vertex against every triangle's circumcircle (exact; a point on the circle is
// legal). Independent of the adjacency the local check derives; meant for small meshes and as
// a witness of `delaunay` in tests. Property name "delaunay". `index_base` as Expect's.
std::vector<Violation> delaunay_global(const Input& input, const Mesh& mesh,
                                       unsigned index_base = 0);

inline constexpr uint64_t kGlobalWitnessPairs = 200000;

// Brute-force witness of constrained-delaunay, O(triangles × vertices × nearby constraint
// edges): for every triangle, no input point or mesh vertex strictly inside its circumcircle
// may be visible from its interior, visibility being blocked by the constraint chains (the
// mesh's edges on input segments, traced as `constraints` traces them, tolerance included).
// Exact; the argument that the sector test decides visibility is in constrained_global.cpp. It
// derives the mesh's adjacency itself (valid's layers) and needs an embedding: otherwise it
// returns one violation saying so. Property name "constrained-delaunay"; `index_base` as
// Expect's.
std::vector<Violation> constrained_delaunay_global(const Input& input, const Mesh& mesh,
                                                   unsigned index_base = 0);

// Whether two meshes of one input have the same Delaunay subdivision: in each, triangles are
// merged across every edge whose four points are exactly cocircular; the resulting regions
// (compared by their boundary edges, by coordinates) must be equal. Reports the first region
// that differs, with its vertices. Property name "same-subdivision". `index_base` as Expect's
// (for the vertex the reason names).
// Steiner points: two meshes may place a crossing's Steiner point a few ulps apart. Before the
// comparison each Steiner vertex of b (index >= input.points.size()) within tolerance T (above:
// |p - q| <= T, M over both points; exact) of a Steiner vertex of a takes that vertex's
// coordinates (the nearest, exactly, if several; the lowest index among equally near ones); one
// with none keeps its own, and the region it bounds then differs.
std::vector<Violation> same_subdivision(const Input& input, const Mesh& a, const Mesh& b,
                                        unsigned index_base = 0);

// Whether two input segments cross: their interiors meet in exactly one point (exact).
// Segments that touch, overlap collinearly or pass through a vertex do not cross.
bool segments_cross(const Input& input);
// Whether some crossing's point is not a pair of doubles (exact). A triangulator must then
// construct a rounded point or snap to a vertex, by a rounding policy of its own that no CDT
// definition fixes, and two correct meshes may differ near the crossing: the campaign and the
// tests compare subdivisions only for inputs without such crossings (a crossing at a
// representable point, such as two lattice segments, is exact and compared).
bool crossing_rounded(const Input& input);
// Whether a hole seed lies exactly on an input point or segment. The seed then starts from one
// triangle that holds it, on one side of the segment or another — no definition says which —
// and two correct meshes may differ (Triangle's and CGAL's locate both pick one); the domain
// check accepts either. Compared only without such seeds.
bool seed_on_constraint(const Input& input);

// Whether every crossing of two input segments is a vertex of the mesh, exactly (nothing is
// constructed: a point on both lines is their one common point). False when some crossing is no
// pair of doubles. A triangulator that snapped a crossing to a vertex a few ulps away (cdt.h)
// made a mesh that is certified but not comparable with another implementation's.
bool crossings_are_vertices(const Input& input, const Mesh& mesh);

// "dt" | "cdt" | "conforming" | "quality"; std::invalid_argument otherwise.
Expectation parse_expectation(std::string_view text);
std::string_view expectation_name(Expectation kind);

}  // namespace circumspect::properties
