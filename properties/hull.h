#pragma once
// Internal: where points sit on the exact convex hull (input_points.h convex_hull).

#include <cstdint>
#include <optional>
#include <vector>

#include "core/types.h"

namespace circumspect::properties::detail {

// Strict order along the directed line a → b, a != b (exact: coordinate comparisons only;
// meaningful for points on that line).
struct Along {
  int dx, dy;
  Along(const Point& a, const Point& b)
      : dx((b.x > a.x) - (b.x < a.x)), dy((b.y > a.y) - (b.y < a.y)) {}
  bool before(const Point& p, const Point& q) const {
    if (dx != 0) return dx > 0 ? p.x < q.x : p.x > q.x;
    return dy > 0 ? p.y < q.y : p.y > q.y;
  }
};

// Exact: p lies on the closed segment [a, b].
bool on_segment(const Point& a, const Point& b, const Point& p);

// The hull edge e (from hull[e] to hull[e+1 mod h]) whose half-open extent [hull[e], hull[e+1])
// contains p, or none when p is not on the hull boundary. `pts` holds the hull's points.
std::optional<uint32_t> hull_edge_of(const std::vector<Point>& pts,
                                     const std::vector<uint32_t>& hull, const Point& p);

// Exact: p lies strictly outside the convex polygon `hull` (counter-clockwise, as
// input_points.h builds it; fewer than 3 vertices: every point is outside).
bool outside_hull(const std::vector<Point>& pts, const std::vector<uint32_t>& hull, const Point& p);

}  // namespace circumspect::properties::detail
