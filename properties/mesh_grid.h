#pragma once
// Internal: a uniform grid over a mesh's used vertices and triangles (local numbers), so that a
// query along a segment visits the few cells it passes instead of the whole mesh. Used by the
// piecewise tracing of constraints.h, where a segment's kept pieces and the gaps between them
// need the mesh vertices near the segment and the triangles a gap might meet.
//
// Queries are supersets, never guesses: the cells of a vertex, of a triangle's bounding box and
// of a query are computed by one monotone function of a coordinate, so a point inside a box
// lands in a cell of the box's range whatever the rounding; and the query path is covered by
// boxes of sub-pieces whose computed ends are off by a few ulps at most, which the widening
// (at least tolerance_reach of the largest coordinate, segment_index.h) exceeds. Every verdict
// is then taken exactly by the caller.

#include <cstdint>
#include <vector>

#include "core/types.h"
#include "properties/flat_vector.h"

namespace circumspect::properties::detail {

// Triangles sit in a hierarchy of such grids, each level's cells twice the size of the one
// below: a triangle in the finest level whose bounding box meets at most 2 × 2 of its cells.
// Registering every triangle in every cell of its box at the finest level alone made meshes with
// many long triangles fill it quadratically (a fuzz_refine unit spent 45 s there under ASan); a
// query visits its path's cells at every level, few at the coarse ones.
class MeshGrid {
 public:
  // About one cell per vertex over the vertices' bounding box. Requires finite coordinates.
  MeshGrid(const FlatVector<Point>& points, const FlatVector<Triangle>& triangles);

  // The vertices in the cells met by [p, q] widened by r on every side (r >= 0), each once,
  // sorted: a superset of the vertices within r of the segment (minus rounding of the ends).
  std::vector<uint32_t> vertices_near(const Point& p, const Point& q, double r) const;
  // The same for triangles whose bounding box may meet [p, q] widened by r.
  std::vector<uint32_t> triangles_near(const Point& p, const Point& q, double r) const;
  // Cell entries held for the triangles, over all levels: at most 4 per triangle.
  std::size_t triangle_entries() const;

 private:
  // One uniform grid: cells of width × height from the common corner lo_.
  struct Level {
    double width = 0, height = 0;
    uint32_t columns = 1, rows = 1;
    // Compressed cell lists: the items of cell c are items[start[c] .. start[c + 1]).
    std::vector<uint32_t> start, items;
    uint32_t column(double x, double lo) const;
    uint32_t row(double y, double lo) const;
  };
  std::vector<uint32_t> cells_along(const Level& level, const Point& p, const Point& q,
                                    double r) const;
  void gather(const Level& level, const Point& p, const Point& q, double r,
              std::vector<uint32_t>& found) const;

  Point lo_{0, 0};
  Level vertices_;
  std::vector<Level> triangles_;  // finest first
};

}  // namespace circumspect::properties::detail
