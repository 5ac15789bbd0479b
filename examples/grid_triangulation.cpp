#include "grid_triangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <utility>

namespace example {

circumspect::Mesh triangulate_grid(const circumspect::Input& input, Diagonals diagonals) {
  if (input.points.empty()) throw std::invalid_argument("no points");
  std::map<std::pair<long, long>, uint32_t> index;  // lattice coordinates → point index
  long x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (uint32_t i = 0; i < input.points.size(); ++i) {
    const auto [x, y] = input.points[i];
    if (x != std::floor(x) || y != std::floor(y) || std::abs(x) > 1e6 || std::abs(y) > 1e6)
      throw std::invalid_argument("a point is not on the integer lattice");
    const long ix = long(x), iy = long(y);
    if (!index.emplace(std::pair{ix, iy}, i).second)
      throw std::invalid_argument("a lattice point is repeated");
    if (i == 0 || ix < x0) x0 = ix;
    if (i == 0 || ix > x1) x1 = ix;
    if (i == 0 || iy < y0) y0 = iy;
    if (i == 0 || iy > y1) y1 = iy;
  }
  if (index.size() != std::size_t(x1 - x0 + 1) * std::size_t(y1 - y0 + 1))
    throw std::invalid_argument("the points are not a full rectangle of the lattice");

  circumspect::Mesh mesh{input.points, {}, {}};
  for (long y = y0; y < y1; ++y)
    for (long x = x0; x < x1; ++x) {
      if (diagonals == Diagonals::skip_one_square && x == x0 + 1 && y == y0 + 1) continue;
      // Corners counter-clockwise from the lower left: both triangles stay counter-clockwise.
      const uint32_t a = index.at({x, y}), b = index.at({x + 1, y});
      const uint32_t c = index.at({x + 1, y + 1}), d = index.at({x, y + 1});
      if (diagonals == Diagonals::alternating && (x + y) % 2 != 0) {
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({b, c, d});
      } else {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      }
    }
  return mesh;
}

}  // namespace example
