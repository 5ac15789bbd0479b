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
  Level& v = vertices_;
  std::tie(v.columns, v.rows) = grid_shape(points.size(), hi.x - lo.x, hi.y - lo.y);
  v.width = (hi.x - lo.x) / v.columns;
  v.height = (hi.y - lo.y) / v.rows;
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  pairs.reserve(points.size());
  for (uint32_t i = 0; i < points.size(); ++i)
    pairs.push_back({v.row(points[i].y, lo_.y) * v.columns + v.column(points[i].x, lo_.x), i});
  compress(pairs, std::size_t(v.columns) * v.rows, v.start, v.items);

  // The levels: the vertices' grid, then cells of twice the size until one cell is left.
  for (uint32_t k = 0;; ++k) {
    Level level;
    level.columns = k == 0 ? v.columns : (triangles_.back().columns + 1) / 2;
    level.rows = k == 0 ? v.rows : (triangles_.back().rows + 1) / 2;
    level.width = std::ldexp(v.width, int(k));
    level.height = std::ldexp(v.height, int(k));
    triangles_.push_back(std::move(level));
    if (triangles_.back().columns == 1 && triangles_.back().rows == 1) break;
  }
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> per_level(triangles_.size());
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    const Point &a = points[triangles[t][0]], &b = points[triangles[t][1]],
                &c = points[triangles[t][2]];
    const double x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
    const double y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
    // The finest level where the box meets at most 2 × 2 cells (the coarsest has one cell).
    for (std::size_t k = 0; k < triangles_.size(); ++k) {
      const Level& level = triangles_[k];
      const uint32_t c0 = level.column(x0, lo_.x), c1 = level.column(x1, lo_.x);
      const uint32_t r0 = level.row(y0, lo_.y), r1 = level.row(y1, lo_.y);
      if (k + 1 < triangles_.size() && (c1 - c0 > 1 || r1 - r0 > 1)) continue;
      for (uint32_t r = r0; r <= r1; ++r)
        for (uint32_t col = c0; col <= c1; ++col)
          per_level[k].push_back({r * level.columns + col, t});
      break;
    }
  }
  for (std::size_t k = 0; k < triangles_.size(); ++k) {
    Level& level = triangles_[k];
    compress(per_level[k], std::size_t(level.columns) * level.rows, level.start, level.items);
  }
}

uint32_t MeshGrid::Level::column(double x, double lo) const {
  return cell_of(x, lo, width, columns);
}
uint32_t MeshGrid::Level::row(double y, double lo) const { return cell_of(y, lo, height, rows); }

// The segment in k sub-pieces of about one cell each (k bounded by the grid's perimeter: fewer
// pieces only make larger boxes, never miss a cell), each piece's box widened by r.
std::vector<uint32_t> MeshGrid::cells_along(const Level& level, const Point& p, const Point& q,
                                            double r) const {
  const uint32_t limit = level.columns + level.rows;
  double span = 0;
  if (level.columns > 1) span = std::max(span, std::abs(q.x - p.x) / level.width);
  if (level.rows > 1) span = std::max(span, std::abs(q.y - p.y) / level.height);
  const uint32_t k = 1 + (std::isfinite(span) && span < limit ? static_cast<uint32_t>(span) : limit);
  std::vector<uint32_t> cells;
  for (uint32_t i = 0; i < k; ++i) {
    const Point s0 = i == 0 ? p : lerp(p, q, double(i) / k);
    const Point s1 = i + 1 == k ? q : lerp(p, q, double(i + 1) / k);
    const uint32_t c0 = level.column(std::min(s0.x, s1.x) - r, lo_.x),
                   c1 = level.column(std::max(s0.x, s1.x) + r, lo_.x);
    const uint32_t r0 = level.row(std::min(s0.y, s1.y) - r, lo_.y),
                   r1 = level.row(std::max(s0.y, s1.y) + r, lo_.y);
    for (uint32_t y = r0; y <= r1; ++y)
      for (uint32_t x = c0; x <= c1; ++x) cells.push_back(y * level.columns + x);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

void MeshGrid::gather(const Level& level, const Point& p, const Point& q, double r,
                      std::vector<uint32_t>& found) const {
  if (level.items.empty()) return;
  for (uint32_t c : cells_along(level, p, q, r))
    found.insert(found.end(), level.items.begin() + level.start[c],
                 level.items.begin() + level.start[c + 1]);
}

std::vector<uint32_t> MeshGrid::vertices_near(const Point& p, const Point& q, double r) const {
  std::vector<uint32_t> found;
  gather(vertices_, p, q, r, found);
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

std::vector<uint32_t> MeshGrid::triangles_near(const Point& p, const Point& q, double r) const {
  std::vector<uint32_t> found;
  for (const Level& level : triangles_) gather(level, p, q, r, found);
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

std::size_t MeshGrid::triangle_entries() const {
  std::size_t n = 0;
  for (const Level& level : triangles_) n += level.items.size();
  return n;
}

}  // namespace circumspect::properties::detail
