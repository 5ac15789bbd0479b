#include "oracle/brute_force.h"

#include <algorithm>

#include "oracle/exact.h"

namespace circumspect::oracle {
namespace {

// First copies only: index i is kept when no earlier point has its coordinates.
std::vector<uint32_t> first_copies(const std::vector<Point>& points) {
  std::vector<uint32_t> keep;
  for (uint32_t i = 0; i < points.size(); ++i) {
    bool seen = false;
    for (uint32_t j : keep) seen = seen || points[j] == points[i];
    if (!seen) keep.push_back(i);
  }
  return keep;
}

// Points on a circle are in convex position, so seen from the first of them every other one
// lies in an open half-plane and orient2d orders them (a strict weak order by angle).
void order_counter_clockwise(const std::vector<Point>& p, std::vector<uint32_t>& region) {
  const Point& pivot = p[region[0]];
  std::sort(region.begin() + 1, region.end(),
            [&](uint32_t a, uint32_t b) { return orient2d(pivot, p[a], p[b]) > 0; });
}

// The region whose three least indices are i < j < k, or empty when their circle holds a
// point strictly inside or a cocircular point of smaller index than k.
std::vector<uint32_t> region_from(const std::vector<Point>& p, const std::vector<uint32_t>& ids,
                                  uint32_t i, uint32_t j, uint32_t k) {
  int o = orient2d(p[i], p[j], p[k]);
  if (o == 0) return {};
  std::vector<uint32_t> region = {i, j, k};
  for (uint32_t l : ids) {
    if (l == i || l == j || l == k) continue;
    int s = o * incircle(p[i], p[j], p[k], p[l]);  // > 0: strictly inside
    if (s > 0 || (s == 0 && l < k)) return {};
    if (s == 0) region.push_back(l);
  }
  order_counter_clockwise(p, region);
  return region;
}

}  // namespace

std::vector<std::vector<uint32_t>> brute_force_delaunay_regions(const std::vector<Point>& points) {
  const std::vector<uint32_t> ids = first_copies(points);
  std::vector<std::vector<uint32_t>> regions;
  for (std::size_t a = 0; a < ids.size(); ++a)
    for (std::size_t b = a + 1; b < ids.size(); ++b)
      for (std::size_t c = b + 1; c < ids.size(); ++c) {
        auto region = region_from(points, ids, ids[a], ids[b], ids[c]);
        if (!region.empty()) regions.push_back(std::move(region));
      }
  std::sort(regions.begin(), regions.end());
  return regions;
}

std::vector<Triangle> fan_triangulate(const std::vector<std::vector<uint32_t>>& regions) {
  std::vector<Triangle> triangles;
  for (const auto& r : regions)
    for (std::size_t i = 1; i + 1 < r.size(); ++i) triangles.push_back({r[0], r[i], r[i + 1]});
  return triangles;
}

}  // namespace circumspect::oracle
