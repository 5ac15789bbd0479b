#pragma once
// Internal: what the input's points are, independently of any mesh: which copies are duplicates,
// the distinct points in lexicographic order, whether they span the plane, and their exact
// convex hull.

#include <cstdint>
#include <vector>

#include "core/types.h"
#include "properties/flat_vector.h"

namespace circumspect::properties::detail {

struct InputPoints {
  // rep[i]: the least input index whose coordinates equal point i's (DESIGN.md: duplicates are
  // merged onto the first copy). Equality is of values, so -0.0 and 0.0 are one location.
  FlatVector<uint32_t> rep;
  std::vector<uint32_t> distinct;  // the first copies, sorted by (x, y)
  FlatVector<Point> distinct_at;   // their coordinates, in the same order (sequential access)
  bool finite = true;              // every coordinate finite; if not, nothing else is filled
  bool collinear = true;           // fewer than 3 distinct points, or all on one line (exact)

  // DESIGN.md: a correct mesh has triangles exactly when the distinct points span the plane.
  bool expects_triangles() const { return !collinear; }
};

InputPoints analyze_points(const std::vector<Point>& points);

// The convex hull of the distinct points, counter-clockwise from the lexicographically least,
// with every point that lies on a hull edge included as a vertex (exact, Andrew's monotone
// chain popping only strict right turns). Empty when the points are collinear.
std::vector<uint32_t> convex_hull(const std::vector<Point>& points, const InputPoints& info);

// Lexicographic (x, then y) order on locations; the order the hull and the checks use.
inline bool lex_less(const Point& a, const Point& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

}  // namespace circumspect::properties::detail
