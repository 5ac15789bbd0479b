#pragma once
// Internal: the mesh renumbered for memory locality; every checker after layer 1 works on it.
//
// Why: a triangulator's vertex numbers are usually the input's (random in space) and its
// triangle order need not follow space either (CGAL's face container does not), so walking the
// mesh in index order misses the cache on nearly every point and neighbour: measured at 10^6
// points, local Delaunay alone took 0.33 s on CGAL's output against 0.08 s on a mesh whose
// numbering follows space. Here the used vertices are sorted along a Morton (Z-order) curve and
// the triangles by their least vertex, both by radix sort of flat records (no gathers from
// the original arrays beyond one pass over each).
//
// Only the numbering changes: each local triangle keeps its vertices' cyclic order, so
// orientation, adjacency and every property are those of the original mesh. Checkers report
// original numbers through vertex_id / triangle_id (Context's name helpers).

#include <cstdint>
#include <vector>

#include "core/types.h"
#include "properties/flat_vector.h"

namespace circumspect::properties::detail {

struct LocalMesh {
  FlatVector<Point> points;          // the used vertices, in Morton order of their coordinates
  FlatVector<Triangle> triangles;    // every triangle, in local vertex numbers
  FlatVector<uint32_t> vertex_id;    // local vertex → mesh vertex
  FlatVector<uint32_t> local_of;     // mesh vertex → local vertex, or UINT32_MAX when unused
  FlatVector<uint32_t> triangle_id;  // local triangle → mesh triangle
  // Split vertices (valid.cpp, PSLGs only): a vertex whose triangles form several fans gets one
  // copy per further fan, appended after the used vertices with the same point and vertex_id,
  // and the triangles of that fan name the copy. primary[c] is the local vertex c copies
  // (primary[v] = v for the others); empty when nothing is split. local_of names the primary.
  FlatVector<uint32_t> primary;
};

// Appends a copy of local vertex v (see LocalMesh::primary) and returns its number.
uint32_t add_copy(LocalMesh& local, uint32_t v);

// Requires every triangle index in range and every used coordinate finite (layer 1).
// `used[v]` marks the mesh vertices some triangle uses.
LocalMesh make_local(const Mesh& mesh, const std::vector<uint8_t>& used);

}  // namespace circumspect::properties::detail
