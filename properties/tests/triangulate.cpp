#include "properties/tests/triangulate.h"

#include <algorithm>
#include <random>
#include <unordered_map>

#include "oracle/exact.h"

namespace circumspect::test {
namespace {

std::vector<uint32_t> sorted_first_copies(const std::vector<Point>& p) {
  std::vector<uint32_t> ids(p.size());
  for (uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
  std::sort(ids.begin(), ids.end(), [&](uint32_t a, uint32_t b) {
    if (p[a].x != p[b].x) return p[a].x < p[b].x;
    if (p[a].y != p[b].y) return p[a].y < p[b].y;
    return a < b;
  });
  std::vector<uint32_t> out;
  for (uint32_t i : ids)
    if (out.empty() || !(p[out.back()] == p[i])) out.push_back(i);
  return out;
}

// Joins q to every hull edge it sees strictly; `hull` is counter-clockwise.
void insert_outside(const std::vector<Point>& p, std::vector<uint32_t>& hull, uint32_t q,
                    std::vector<Triangle>& tris) {
  const std::size_t h = hull.size();
  auto sees = [&](std::size_t i) {
    return oracle::orient2d(p[hull[i]], p[hull[(i + 1) % h]], p[q]) < 0;
  };
  std::size_t s = 0;
  while (!(sees(s) && !sees((s + h - 1) % h))) ++s;  // first edge of the visible chain
  std::rotate(hull.begin(), hull.begin() + s, hull.end());
  std::size_t r = 0;
  while (r < h && sees(r)) {
    tris.push_back({hull[(r + 1) % h], hull[r], q});
    ++r;
  }
  std::vector<uint32_t> next = {hull[0], q};
  next.insert(next.end(), hull.begin() + r, hull.end());
  hull = std::move(next);
}

}  // namespace

std::vector<Triangle> sweep_triangulation(const std::vector<Point>& p) {
  std::vector<uint32_t> ids = sorted_first_copies(p);
  if (ids.size() < 3) return {};
  std::size_t k = 2;
  while (k < ids.size() && oracle::orient2d(p[ids[0]], p[ids[1]], p[ids[k]]) == 0) ++k;
  if (k == ids.size()) return {};
  std::vector<Triangle> tris;
  const bool left = oracle::orient2d(p[ids[0]], p[ids[1]], p[ids[k]]) > 0;
  for (std::size_t i = 0; i + 1 < k; ++i)
    tris.push_back(left ? Triangle{ids[i], ids[i + 1], ids[k]}
                        : Triangle{ids[i + 1], ids[i], ids[k]});
  std::vector<uint32_t> hull(ids.begin(), ids.begin() + k);
  if (left) {
    hull.push_back(ids[k]);
  } else {
    std::reverse(hull.begin() + 1, hull.end());
    hull.insert(hull.begin() + 1, ids[k]);
  }
  for (std::size_t m = k + 1; m < ids.size(); ++m) insert_outside(p, hull, ids[m], tris);
  return tris;
}

void make_delaunay(const std::vector<Point>& p, std::vector<Triangle>& tris) {
  make_constrained_delaunay(p, tris, {});
}

void make_constrained_delaunay(const std::vector<Point>& p, std::vector<Triangle>& tris,
                               const std::vector<Segment>& fixed) {
  auto key = [](uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; };
  std::unordered_map<uint64_t, uint32_t> owner;  // directed edge → its triangle
  std::vector<std::pair<uint32_t, uint32_t>> stack;
  for (uint32_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      owner[key(tris[t][k], tris[t][(k + 1) % 3])] = t;
      stack.push_back({tris[t][k], tris[t][(k + 1) % 3]});
    }
  auto third = [&](uint32_t t, uint32_t a, uint32_t b) {
    for (uint32_t v : tris[t])
      if (v != a && v != b) return v;
    return a;
  };
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    auto i1 = owner.find(key(a, b)), i2 = owner.find(key(b, a));
    if (i1 == owner.end() || i2 == owner.end()) continue;
    if (std::find(fixed.begin(), fixed.end(), Segment{a, b}) != fixed.end() ||
        std::find(fixed.begin(), fixed.end(), Segment{b, a}) != fixed.end())
      continue;
    uint32_t t1 = i1->second, t2 = i2->second;
    uint32_t c = third(t1, a, b), d = third(t2, a, b);
    if (oracle::incircle(p[a], p[b], p[c], p[d]) <= 0) continue;
    // (a, b, c) + (b, a, d) → (a, d, c) + (d, b, c): the quadrilateral a, d, b, c is convex.
    owner.erase(key(a, b));
    owner.erase(key(b, a));
    tris[t1] = {a, d, c};
    tris[t2] = {d, b, c};
    owner[key(a, d)] = t1, owner[key(d, c)] = t1, owner[key(c, a)] = t1;
    owner[key(d, b)] = t2, owner[key(b, c)] = t2, owner[key(c, d)] = t2;
    stack.insert(stack.end(), {{a, d}, {d, b}, {b, c}, {c, a}});
  }
}

Mesh jittered_grid(uint32_t cols, uint32_t rows, double jitter, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Mesh m;
  // Boundary points move only along the boundary, so the hull stays the rectangle.
  for (uint32_t j = 0; j <= rows; ++j)
    for (uint32_t i = 0; i <= cols; ++i) {
      double dx = u(rng), dy = u(rng);
      m.vertices.push_back(
          {i + (i == 0 || i == cols ? 0 : dx), j + (j == 0 || j == rows ? 0 : dy)});
    }
  auto at = [&](uint32_t i, uint32_t j) { return j * (cols + 1) + i; };
  m.triangles.reserve(2 * std::size_t(cols) * rows);
  for (uint32_t j = 0; j < rows; ++j)
    for (uint32_t i = 0; i < cols; ++i) {
      uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      const auto& p = m.vertices;
      if (oracle::incircle(p[a], p[b], p[c], p[d]) > 0) {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      } else {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      }
    }
  return m;
}

Mesh mesh_of(const std::vector<Point>& points, std::vector<Triangle> triangles) {
  return Mesh{points, std::move(triangles), {}};
}

}  // namespace circumspect::test
