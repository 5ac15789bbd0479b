#include "properties/input_points.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "oracle/exact.h"

namespace circumspect::properties::detail {
namespace {

struct Keyed {
  double x, y;
  uint32_t index;
};

// An unsigned key whose order is the order of the doubles, with -0.0 and 0.0 one key (adding
// 0.0 turns -0.0 into 0.0), so equal keys are exactly equal values. Finite values only.
uint64_t order_key(double v) {
  uint64_t bits = std::bit_cast<uint64_t>(v + 0.0);
  return (bits >> 63) ? ~bits : bits | (uint64_t{1} << 63);
}

// Sorts by (x, y, index) as the comparison sort did, by LSD radix on 16-bit digits of the y keys
// then the x keys: each pass is stable and the records start in index order, so ties keep it.
// A pass whose digit is the same for every record is skipped (the high bits often are).
void sort_by_location(FlatVector<Keyed>& keyed) {
  // Below a few thousand records the radix passes cost more than they save: each clears and
  // scans a 65,537-entry bucket array (measured: 70% of a 64-point fuzz execution).
  if (keyed.size() < 4096) {
    std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
      uint64_t ax = order_key(a.x), bx = order_key(b.x);
      if (ax != bx) return ax < bx;
      uint64_t ay = order_key(a.y), by = order_key(b.y);
      if (ay != by) return ay < by;
      return a.index < b.index;
    });
    return;
  }
  FlatVector<Keyed> tmp(keyed.size());
  auto pass = [&](auto digit) {
    std::vector<uint32_t> start(65537, 0);
    for (const Keyed& r : keyed) ++start[digit(r) + 1];
    for (uint32_t b = 0; b < 65536; ++b)
      if (start[b + 1] == keyed.size()) return;  // every record in one bucket: nothing moves
    for (uint32_t b = 0; b < 65536; ++b) start[b + 1] += start[b];
    for (const Keyed& r : keyed) tmp[start[digit(r)]++] = r;
    keyed.swap(tmp);
  };
  for (int shift = 0; shift < 64; shift += 16)
    pass([shift](const Keyed& r) { return uint32_t(order_key(r.y) >> shift) & 0xFFFF; });
  for (int shift = 0; shift < 64; shift += 16)
    pass([shift](const Keyed& r) { return uint32_t(order_key(r.x) >> shift) & 0xFFFF; });
}

bool all_collinear(const FlatVector<Point>& sorted) {
  if (sorted.size() < 3) return true;
  const Point& a = sorted.front();
  const Point& b = sorted.back();  // a != b: distinct and sorted
  for (const Point& p : sorted)
    if (oracle::orient2d(a, b, p) != 0) return false;
  return true;
}

}  // namespace

InputPoints analyze_points(const std::vector<Point>& points) {
  InputPoints info;
  for (const Point& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      info.finite = false;
      return info;
    }
  // Sorted by (x, y, index): ties by index put the first copy of each location first.
  FlatVector<Keyed> keyed(points.size());
  for (uint32_t i = 0; i < points.size(); ++i) keyed[i] = {points[i].x, points[i].y, i};
  sort_by_location(keyed);
  info.rep.resize(points.size());
  info.distinct.reserve(points.size());
  info.distinct_at.reserve(points.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    bool same = k > 0 && keyed[k].x == keyed[k - 1].x && keyed[k].y == keyed[k - 1].y;
    if (same) {
      info.rep[keyed[k].index] = info.rep[keyed[k - 1].index];
    } else {
      info.rep[keyed[k].index] = keyed[k].index;
      info.distinct.push_back(keyed[k].index);
      info.distinct_at.push_back({keyed[k].x, keyed[k].y});
    }
  }
  info.collinear = all_collinear(info.distinct_at);
  return info;
}

std::vector<uint32_t> convex_hull(const std::vector<Point>& /*points*/, const InputPoints& info) {
  if (info.collinear) return {};
  const FlatVector<Point>& p = info.distinct_at;  // sorted; positions, not input indices
  // Lower chain left to right, then upper chain right to left. Popping only on a strict right
  // turn keeps points on hull edges. Collinear runs cannot fold back: the order is strictly
  // monotone along every line, and a chain never holds three collinear points with the middle
  // one outside the segment of the other two.
  std::vector<uint32_t> hull;
  auto build = [&](auto step, std::size_t first, std::size_t count) {
    std::size_t base = hull.size();
    for (std::size_t n = 0, i = first; n < count; ++n, i = step(i)) {
      while (hull.size() >= base + 2 &&
             oracle::orient2d(p[hull[hull.size() - 2]], p[hull.back()], p[i]) < 0)
        hull.pop_back();
      hull.push_back(i);
    }
    hull.pop_back();  // the last point starts the other chain
  };
  const std::size_t n = p.size();
  build([](std::size_t i) { return i + 1; }, 0, n);
  build([](std::size_t i) { return i - 1; }, n - 1, n);
  for (uint32_t& h : hull) h = info.distinct[h];
  return hull;
}

}  // namespace circumspect::properties::detail
