#pragma once
// Internal: what the checkers share about one (input, mesh, expectation), derived once.
// The `valid` layers (valid.cpp) fill `level`, `local`, `topology` and `cycles`; every later
// checker reads them and must look at `level` first.
//
// Numbering: from level indexed on, checkers work in the local numbering of local_mesh.h
// (vertices and triangles renumbered for locality). For a PSLG whose kept regions touch at a
// vertex, from level manifold on the local triangles name one copy of that vertex per fan
// (LocalMesh::primary; the copies have the vertex's point and original number), while the
// topology's origin/dest/apex, the cycles and the constraint chains name the primary vertex. Topology, cycles and constraint chains are
// in local numbers; violations must name original ones: vids()/tids() map lists, vname(),
// tname() and ename() format them for reasons. Original-numbered data: mesh, used, at().
// Reasons show every vertex, triangle, input point, segment and hole index in the user's
// numbering (Expect::index_base): local names through vname/tname/ename, original ones through
// num()/tri(). Violation::triangles and ::vertices stay 0-based original numbers.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "properties/check.h"
#include "properties/input_points.h"
#include "properties/local_mesh.h"
#include "properties/topology.h"

namespace circumspect::properties::detail {

// How far the triangle list is known to be sound.
enum class Level {
  broken,    // an index out of range, a repeated index or a non-finite used coordinate
  indexed,   // adjacency built, but the structure layer failed
  manifold,  // every triangle CCW, edge-manifold, single fans: boundary cycles are traced
  embedded,  // and valid's covering argument holds: no overlap, boundary cycles simple
};

// One closed boundary curve: edge i runs vertices[i] → vertices[i+1 mod k] and is the
// half-edge halfedges[i], whose triangle lies on its left; apex is that triangle's third vertex
// for edge 0. Vertices are primary numbers (local_mesh.h): where kept regions touch at a vertex
// (a split vertex) several cycles pass through it, one per fan, or one cycle more than once;
// vertices[0] is a vertex that is not split whenever the cycle has one.
struct Cycle {
  std::vector<uint32_t> vertices;
  std::vector<uint32_t> halfedges;
  uint32_t apex = 0;
};

inline uint64_t edge_key(uint32_t u, uint32_t v) {
  return u < v ? (uint64_t(u) << 32 | v) : (uint64_t(v) << 32 | u);
}

// The input segments as chains of mesh edges (constraints.cpp), derived once at level manifold.
struct ConstraintChains {
  std::vector<uint64_t> edges;  // sorted edge_keys of every mesh edge on a found chain
  // Chains that needed the tolerance (constraints.h): their segments (original numbers, sorted)
  // and the chain vertices that lie only within tolerance of their segment (local, sorted).
  std::vector<uint32_t> tolerance_segments;
  std::vector<uint32_t> tolerance_vertices;
  bool contains(uint32_t u, uint32_t v) const;
};

struct Context {
  Context(const Input& input, const Mesh& mesh, const Expect& expect);

  const Input& input;
  const Mesh& mesh;
  Expect expect;
  bool pslg;  // segments and holes count (every expectation but dt)
  bool steiner_allowed;      // conforming, quality: Steiner points anywhere (used, distinct)
  bool steiner_at_crossings;  // cdt: Steiner points only at crossings of input segments
  InputPoints points;

  Level level = Level::broken;
  std::vector<uint8_t> used;         // per mesh vertex: used by an in-range triangle
  std::optional<LocalMesh> local;    // from level indexed on
  std::optional<Topology> topology;  // of local->triangles, from level indexed on
  std::vector<Cycle> cycles;         // boundary cycles, from level manifold on
  std::size_t outer = SIZE_MAX;      // the cycle through the least used vertex (lexicographic)

  const Point& at(uint32_t v) const { return mesh.vertices[v]; }  // original number
  // Local numbering.
  const FlatVector<Point>& lpoints() const { return local->points; }
  const FlatVector<Triangle>& ltriangles() const { return local->triangles; }
  const Point& lp(uint32_t v) const { return local->points[v]; }
  uint32_t vid(uint32_t v) const { return local->vertex_id[v]; }
  uint32_t tid(uint32_t t) const { return local->triangle_id[t]; }
  std::vector<uint32_t> vids(std::vector<uint32_t> vs) const;
  std::vector<uint32_t> tids(std::vector<uint32_t> ts) const;
  unsigned base() const { return expect.index_base; }
  // An original (0-based) vertex, triangle, input point, segment or hole index, as the user's
  // files number it.
  std::string num(uint64_t original) const;
  std::string tri(uint32_t original_t) const;              // tri_text of an original triangle
  std::string vname(uint32_t v) const;                     // "17"
  std::string tname(uint32_t t) const;                     // "triangle 5 (17, 3, 8)", as given
  std::string ename(uint32_t u, uint32_t v) const;         // "edge (17, 3)"
  std::string sorted_ename(uint32_t u, uint32_t v) const;  // "edge (3, 17)"
  const std::vector<uint32_t>& hull();     // exact convex hull of the input (input_points.h)
  std::optional<ConstraintChains> chains;  // filled by constraint_chains() (constraints.h)
  std::vector<std::string> notes;          // for Report::notes: how verdicts were reached

 private:
  std::optional<std::vector<uint32_t>> hull_;
};

}  // namespace circumspect::properties::detail
