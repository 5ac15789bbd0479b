#pragma once
// Internal: the boundary of a manifold triangle list as closed cycles, and the exact tests on
// those cycles that valid.cpp's covering argument rests on.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/types.h"
#include "properties/context.h"
#include "properties/topology.h"

namespace circumspect::properties::detail {

// Requires level manifold (each boundary copy of a vertex has exactly one boundary half-edge
// leaving it and one entering it), so the boundary half-edges split into cycles that are
// disjoint but at split vertices (one visit per copy; context.h).
std::vector<Cycle> trace_cycles(const Topology& topology);

struct CycleDefect {
  uint32_t vertex;     // where the test failed
  std::string reason;  // ends with "at vertex": the caller appends the vertex's name
};

// Whether the closed polygon turns left or goes straight at every vertex (never turns back)
// and its direction turns through exactly one full revolution: exactly the boundaries of convex
// polygons with nonempty interior, traversed counter-clockwise, each vertex once. (A direction
// that only turns left, by less than half a turn per vertex, passes the reference direction
// (1, 0) once per revolution; that count is `revolutions`.)
std::optional<CycleDefect> convex_once(std::span<const Point> pts, const Cycle& cycle);

// Edge `index` of cycle `cycle`.
struct CycleEdge {
  std::size_t cycle, index;
};
// The first two edges, over all cycles, that share a point other than the common vertex of two
// consecutive edges of one cycle or a split vertex both end at. None ⇔ every cycle is a simple
// closed curve and the cycles are pairwise disjoint, but for touching at split vertices. Edges are paired by overlapping bounding boxes (sweep in x): near linear
// for ordinary boundaries, quadratic when many boundary edges overlap in x.
std::optional<std::pair<CycleEdge, CycleEdge>> first_contact(std::span<const Point> pts,
                                                             const std::vector<Cycle>& cycles);

// Winding number of the cycle around p (exact crossing rule); `on_cycle` is set when p lies on
// one of its edges, and the winding number is then meaningless.
int winding(std::span<const Point> pts, const Cycle& cycle, const Point& p, bool& on_cycle);

// The same for a polygon given by its points.
int winding(std::span<const Point> polygon, const Point& p, bool& on_polygon);

// Winding number of `cycle` around a point just left of edge 0 of `beside`, next to its first
// vertex: v + ε(u − v) + ε²(w − v), v → u that edge and w = beside.apex, as ε → 0. The point lies
// inside the triangle on that edge and on no line through two vertices, so the winding number is
// always defined; decided exactly (lexicographic signs of orient2d and of y differences).
int winding_beside(std::span<const Point> pts, const Cycle& cycle, const Cycle& beside);

// Orientation of a simple cycle (simple after its split vertices are pulled into their fans,
// valid.cpp): +1 counter-clockwise, −1 clockwise; winding_beside of the cycle itself.
int simple_orientation(std::span<const Point> pts, const Cycle& cycle);

}  // namespace circumspect::properties::detail
