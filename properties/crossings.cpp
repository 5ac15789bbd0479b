// Whether two input segments cross, and whether a crossing must be rounded (check.h): a sweep over the segments' x-extents, each pair
// whose bounding boxes meet decided exactly.

#include <algorithm>
#include <cmath>
#include <numeric>

#include "oracle/exact.h"
#include "properties/check.h"
#include "properties/input_points.h"

namespace circumspect::properties {

namespace {

// Calls found(a, b, c, d) for pairs of crossing segments until it returns true.
template <class Found>
bool any_crossing(const Input& input, Found found) {
  const auto& p = input.points;
  std::vector<uint32_t> order;
  for (uint32_t s = 0; s < input.segments.size(); ++s) {
    const auto [i, j] = input.segments[s];
    if (i < p.size() && j < p.size() && !(p[i] == p[j])) order.push_back(s);
  }
  auto lo_x = [&](uint32_t s) {
    return std::min(p[input.segments[s][0]].x, p[input.segments[s][1]].x);
  };
  auto hi_x = [&](uint32_t s) {
    return std::max(p[input.segments[s][0]].x, p[input.segments[s][1]].x);
  };
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return lo_x(a) < lo_x(b); });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Point &a = p[input.segments[order[k]][0]], &b = p[input.segments[order[k]][1]];
    const double right = hi_x(order[k]);
    for (std::size_t l = k + 1; l < order.size() && lo_x(order[l]) <= right; ++l) {
      const Point &c = p[input.segments[order[l]][0]], &d = p[input.segments[order[l]][1]];
      if (std::max(c.y, d.y) < std::min(a.y, b.y) || std::min(c.y, d.y) > std::max(a.y, b.y))
        continue;
      if (oracle::orient2d(a, b, c) * oracle::orient2d(a, b, d) < 0 &&
          oracle::orient2d(c, d, a) * oracle::orient2d(c, d, b) < 0 && found(a, b, c, d))
        return true;
    }
  }
  return false;
}

}  // namespace

bool segments_cross(const Input& input) {
  return any_crossing(input, [](const Point&, const Point&, const Point&, const Point&) {
    return true;
  });
}

// A candidate in doubles, then an exact test: a point on both lines is their meeting point. A
// wrong candidate only makes the answer "rounded" (the comparison is skipped), never wrong the
// other way.
bool crossing_rounded(const Input& input) {
  return any_crossing(input, [](const Point& a, const Point& b, const Point& c, const Point& d) {
    const double oa = (d.x - c.x) * (a.y - c.y) - (d.y - c.y) * (a.x - c.x);
    const double ob = (d.x - c.x) * (b.y - c.y) - (d.y - c.y) * (b.x - c.x);
    const Point s{(oa * b.x - ob * a.x) / (oa - ob), (oa * b.y - ob * a.y) / (oa - ob)};
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) return true;
    return oracle::orient2d(a, b, s) != 0 || oracle::orient2d(c, d, s) != 0;
  });
}

bool seed_on_constraint(const Input& input) {
  const auto& p = input.points;
  for (const Point& h : input.holes) {
    for (const Point& q : p)
      if (q == h) return true;
    for (const auto& [i, j] : input.segments) {
      if (i >= p.size() || j >= p.size()) continue;
      const Point &a = p[i], &b = p[j];
      if (std::min(a.x, b.x) <= h.x && h.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= h.y &&
          h.y <= std::max(a.y, b.y) && oracle::orient2d(a, b, h) == 0)
        return true;
    }
  }
  return false;
}

bool crossings_are_vertices(const Input& input, const Mesh& mesh) {
  std::vector<Point> at = mesh.vertices;
  std::sort(at.begin(), at.end(), detail::lex_less);
  return !any_crossing(input, [&](const Point& a, const Point& b, const Point& c, const Point& d) {
    // The candidate of crossing_rounded; when it is on both lines it is the crossing (their one
    // common point), else the crossing is no pair of doubles and no vertex can be it.
    const double oa = (d.x - c.x) * (a.y - c.y) - (d.y - c.y) * (a.x - c.x);
    const double ob = (d.x - c.x) * (b.y - c.y) - (d.y - c.y) * (b.x - c.x);
    const Point x{(oa * b.x - ob * a.x) / (oa - ob), (oa * b.y - ob * a.y) / (oa - ob)};
    if (!std::isfinite(x.x) || !std::isfinite(x.y)) return true;
    if (oracle::orient2d(a, b, x) != 0 || oracle::orient2d(c, d, x) != 0) return true;
    return !std::binary_search(at.begin(), at.end(), x, detail::lex_less);
  });
}

}  // namespace circumspect::properties
