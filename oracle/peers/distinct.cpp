#include <algorithm>
#include <numeric>

#include "oracle/peers/peers.h"

namespace circumspect::oracle {

std::vector<uint32_t> first_copies(const std::vector<Point>& points) {
  std::vector<uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  // Sort by location, ties by index, so the first of each run of equal points is the first copy.
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const Point &p = points[a], &q = points[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return a < b;
  });
  std::vector<uint32_t> first(points.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    first[order[i]] = (i > 0 && points[order[i]] == points[order[i - 1]]) ? first[order[i - 1]] : order[i];
  return first;
}

std::vector<uint32_t> distinct_point_indices(const std::vector<Point>& points) {
  std::vector<uint32_t> first = first_copies(points), distinct;
  for (uint32_t i = 0; i < first.size(); ++i)
    if (first[i] == i) distinct.push_back(i);
  return distinct;
}

}  // namespace circumspect::oracle
