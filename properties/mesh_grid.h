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

class MeshGrid {
 public:
  // About one cell per vertex over the vertices' bounding box. Requires finite coordinates.
  MeshGrid(const FlatVector<Point>& points, const FlatVector<Triangle>& triangles);

  // The vertices in the cells met by [p, q] widened by r on every side (r >= 0), each once,
  // sorted: a superset of the vertices within r of the segment (minus rounding of the ends).
  std::vector<uint32_t> vertices_near(const Point& p, const Point& q, double r) const;
  // The same for triangles whose bounding box may meet [p, q] widened by r.
  std::vector<uint32_t> triangles_near(const Point& p, const Point& q, double r) const;

 private:
  uint32_t column(double x) const;
  uint32_t row(double y) const;
  std::vector<uint32_t> cells_along(const Point& p, const Point& q, double r) const;
  std::vector<uint32_t> gather(const std::vector<uint32_t>& start,
                               const std::vector<uint32_t>& items, const Point& p,
                               const Point& q, double r) const;

  Point lo_{0, 0};
  double width_ = 0, height_ = 0;  // of a cell
  uint32_t columns_ = 1, rows_ = 1;
  // Compressed cell lists: the items of cell c are items[start[c] .. start[c + 1]).
  std::vector<uint32_t> vertex_start_, vertex_items_, triangle_start_, triangle_items_;
};

}  // namespace circumspect::properties::detail
