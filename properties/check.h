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
// cdt         constrained Delaunay triangulation of the PSLG, no Steiner points.
// conforming  every segment present as a chain of subsegments, Steiner points allowed, every
//             edge (constraint edges included) locally Delaunay.
// quality     conforming in shape, constrained Delaunay, plus min-angle/max-area bounds.
enum class Expectation { dt, cdt, conforming, quality };

struct Expect {
  Expectation kind = Expectation::dt;
  double min_angle_deg = 0;  // 0 = no bound; otherwise 0 < bound < 180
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
  bool ok() const { return violations.empty(); }
};

// Runs the properties `expect` selects:
//   dt         valid, vertices, euler, hull, delaunay
//   cdt        valid, vertices, euler, constraints, domain, constrained-delaunay
//   conforming valid, vertices, euler, constraints, domain, delaunay
//   quality    valid, vertices, euler, constraints, domain, constrained-delaunay
// and min-angle / max-area whenever their bound is given (nonzero), whatever the kind.
// Each property reports at most 100 violations, then one summary violation counting the rest.
// std::invalid_argument for a bound out of range (min-angle outside (0, 180), max-area < 0).
Report check(const Input& input, const Mesh& mesh, const Expect& expect);

// Brute-force empty-circle check, O(triangles × vertices): every distinct input point and every
// used mesh vertex against every triangle's circumcircle (exact; a point on the circle is
// legal). Independent of the adjacency the local check derives; meant for small meshes and as
// a witness of `delaunay` in tests. Property name "delaunay". `index_base` as Expect's.
std::vector<Violation> delaunay_global(const Input& input, const Mesh& mesh,
                                       unsigned index_base = 0);

// Whether two meshes of one input have the same Delaunay subdivision: in each, triangles are
// merged across every edge whose four points are exactly cocircular; the resulting regions
// (compared by their boundary edges, by coordinates) must be equal. Reports the first region
// that differs, with its vertices. Property name "same-subdivision". `index_base` as Expect's
// (for the vertex the reason names).
std::vector<Violation> same_subdivision(const Input& input, const Mesh& a, const Mesh& b,
                                        unsigned index_base = 0);

// "dt" | "cdt" | "conforming" | "quality"; std::invalid_argument otherwise.
Expectation parse_expectation(std::string_view text);
std::string_view expectation_name(Expectation kind);

}  // namespace circumspect::properties
