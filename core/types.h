#pragma once
// The vocabulary every part speaks (DESIGN.md, "Data that crosses a boundary").
// Plain aggregates: no invariants are enforced here; the checkers in properties/ certify them.

#include <array>
#include <cstdint>
#include <vector>

namespace circumspect {

struct Point {
  double x = 0, y = 0;
  // Bitwise-value equality of coordinates (so -0.0 == 0.0, as for the geometry).
  friend bool operator==(const Point&, const Point&) = default;
};

using Segment = std::array<uint32_t, 2>;
using Triangle = std::array<uint32_t, 3>;

// A point set or a planar straight-line graph.
struct Input {
  std::vector<Point> points;
  std::vector<Segment> segments;  // constraints, indices into points
  std::vector<Point> holes;       // hole seeds (Triangle's convention)
};

struct Mesh {
  std::vector<Point> vertices;       // the input points first, in input order; Steiner points after
  std::vector<Triangle> triangles;   // counter-clockwise
  std::vector<Segment> segments;     // constrained (sub)segments in the mesh
};

}  // namespace circumspect
