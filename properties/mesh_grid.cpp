#include "properties/mesh_grid.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace circumspect::properties::detail {
namespace {

// One axis: `count` cells of size `size` from `lo`. Floor of a rounded (x - lo) / size is
// monotone in x, which is all the superset argument of mesh_grid.h needs; infinities (a
// widened query beyond the largest double) clamp to the outer cells.
uint32_t cell_of(double x, double lo, double size, uint32_t count) {
  if (count == 1) return 0;
  const double t = (x - lo) / size;
  if (!(t > 0)) return 0;
  if (t >= count) return count - 1;
  return static_cast<uint32_t>(t);
}

// Cells per axis for n items over a w × h box: about n in all, shaped like the box.
std::pair<uint32_t, uint32_t> grid_shape(std::size_t n, double w, double h) {
  const double target = static_cast<double>(std::max<std::size_t>(n, 1));
  auto clamp = [&](double c) {
    return static_cast<uint32_t>(std::isfinite(c) ? std::clamp(std::ceil(c), 1.0, target) : 1.0);
  };
  if (!std::isfinite(w) || !std::isfinite(h)) return {1, 1};  // spans beyond the doubles
  if (!(w > 0) && !(h > 0)) return {1, 1};
  if (!(w > 0)) return {1, clamp(target)};
  if (!(h > 0)) return {clamp(target), 1};
  const uint32_t columns = clamp(std::sqrt(target * (w / h)));
  return {columns, clamp(target / columns)};
}

// Compressed lists from (cell, item) pairs.
void compress(std::vector<std::pair<uint32_t, uint32_t>>& pairs, std::size_t cells,
              std::vector<uint32_t>& start, std::vector<uint32_t>& items) {
  start.assign(cells + 1, 0);
  for (auto [c, item] : pairs) ++start[c + 1];
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  items.resize(pairs.size());
  std::vector<uint32_t> next(start.begin(), start.end() - 1);
  for (auto [c, item] : pairs) items[next[c]++] = item;
}

Point lerp(const Point& p, const Point& q, double t) {
  // p·(1 - t) + q·t never overflows beyond the larger end; exact at t = 0 and t = 1.
  return {p.x * (1 - t) + q.x * t, p.y * (1 - t) + q.y * t};
}

}  // namespace

MeshGrid::MeshGrid(const FlatVector<Point>& points, const FlatVector<Triangle>& triangles) {
  if (points.size() == 0) return;
  Point lo = points[0], hi = points[0];
  for (const Point& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  lo_ = lo;
  std::tie(columns_, rows_) = grid_shape(points.size(), hi.x - lo.x, hi.y - lo.y);
  width_ = (hi.x - lo.x) / columns_;
  height_ = (hi.y - lo.y) / rows_;
  const std::size_t cells = std::size_t(columns_) * rows_;
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  pairs.reserve(points.size());
  for (uint32_t v = 0; v < points.size(); ++v)
    pairs.push_back({row(points[v].y) * columns_ + column(points[v].x), v});
  compress(pairs, cells, vertex_start_, vertex_items_);
  pairs.clear();
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    const Point &a = points[triangles[t][0]], &b = points[triangles[t][1]],
                &c = points[triangles[t][2]];
    const uint32_t c0 = column(std::min({a.x, b.x, c.x})), c1 = column(std::max({a.x, b.x, c.x}));
    const uint32_t r0 = row(std::min({a.y, b.y, c.y})), r1 = row(std::max({a.y, b.y, c.y}));
    for (uint32_t r = r0; r <= r1; ++r)
      for (uint32_t col = c0; col <= c1; ++col) pairs.push_back({r * columns_ + col, t});
  }
  compress(pairs, cells, triangle_start_, triangle_items_);
}

uint32_t MeshGrid::column(double x) const { return cell_of(x, lo_.x, width_, columns_); }
uint32_t MeshGrid::row(double y) const { return cell_of(y, lo_.y, height_, rows_); }

// The segment in k sub-pieces of about one cell each (k bounded by the grid's perimeter: fewer
// pieces only make larger boxes, never miss a cell), each piece's box widened by r.
std::vector<uint32_t> MeshGrid::cells_along(const Point& p, const Point& q, double r) const {
  const uint32_t limit = columns_ + rows_;
  double span = 0;
  if (columns_ > 1) span = std::max(span, std::abs(q.x - p.x) / width_);
  if (rows_ > 1) span = std::max(span, std::abs(q.y - p.y) / height_);
  const uint32_t k = 1 + (std::isfinite(span) && span < limit ? static_cast<uint32_t>(span) : limit);
  std::vector<uint32_t> cells;
  for (uint32_t i = 0; i < k; ++i) {
    const Point s0 = i == 0 ? p : lerp(p, q, double(i) / k);
    const Point s1 = i + 1 == k ? q : lerp(p, q, double(i + 1) / k);
    const uint32_t c0 = column(std::min(s0.x, s1.x) - r), c1 = column(std::max(s0.x, s1.x) + r);
    const uint32_t r0 = row(std::min(s0.y, s1.y) - r), r1 = row(std::max(s0.y, s1.y) + r);
    for (uint32_t y = r0; y <= r1; ++y)
      for (uint32_t x = c0; x <= c1; ++x) cells.push_back(y * columns_ + x);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

std::vector<uint32_t> MeshGrid::gather(const std::vector<uint32_t>& start,
                                       const std::vector<uint32_t>& items, const Point& p,
                                       const Point& q, double r) const {
  std::vector<uint32_t> found;
  if (start.empty()) return found;
  for (uint32_t c : cells_along(p, q, r))
    found.insert(found.end(), items.begin() + start[c], items.begin() + start[c + 1]);
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

std::vector<uint32_t> MeshGrid::vertices_near(const Point& p, const Point& q, double r) const {
  return gather(vertex_start_, vertex_items_, p, q, r);
}

std::vector<uint32_t> MeshGrid::triangles_near(const Point& p, const Point& q, double r) const {
  return gather(triangle_start_, triangle_items_, p, q, r);
}

}  // namespace circumspect::properties::detail
