#pragma once
// Shared helpers for the property tests: small named inputs, and assertions that a report
// names a property with the expected triangles and vertices.

#include <algorithm>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "properties/check.h"
#include "properties/tests/triangulate.h"

namespace circumspect::test {

using properties::Expect;
using properties::Expectation;
using properties::Report;
using properties::Violation;

inline Input points_input(std::vector<Point> points) { return Input{std::move(points), {}, {}}; }

// The (n+1)×(n+1) integer grid, row by row: every unit square's corners are cocircular.
inline std::vector<Point> lattice_points(uint32_t n) {
  std::vector<Point> p;
  for (uint32_t j = 0; j <= n; ++j)
    for (uint32_t i = 0; i <= n; ++i) p.push_back({double(i), double(j)});
  return p;
}

// A triangulation of lattice_points(n) with each square's diagonal chosen at random: all of them
// are Delaunay triangulations, with the same Delaunay subdivision (the squares).
template <class Rng>
std::vector<Triangle> random_lattice_diagonals(uint32_t n, Rng& rng) {
  std::vector<Triangle> tris;
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) {
      uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if (rng() & 1)
        tris.insert(tris.end(), {{a, b, c}, {a, c, d}});
      else
        tris.insert(tris.end(), {{a, b, d}, {b, c, d}});
    }
  return tris;
}

inline Report check_as(const Input& in, const Mesh& m, Expectation kind = Expectation::dt) {
  return properties::check(in, m, Expect{kind, 0, 0});
}

// PSLG meshes whose domain is the whole convex hull (minus holes): Triangle's -c.
inline Report check_hull_domain(const Input& in, const Mesh& m, Expectation kind) {
  Expect e{kind, 0, 0};
  e.keep_convex_hull = true;
  return properties::check(in, m, e);
}

// Every violation on one line each, for INFO().
inline std::string dump(const std::vector<Violation>& vs) {
  std::ostringstream s;
  for (const auto& v : vs) {
    s << v.property << ": " << v.reason << " [t";
    for (auto t : v.triangles) s << ' ' << t;
    s << " | v";
    for (auto x : v.vertices) s << ' ' << x;
    s << "]\n";
  }
  return s.str();
}
inline std::string dump(const Report& r) {
  std::string s = dump(r.violations);
  for (const auto& k : r.skipped) s += "skipped " + k + "\n";
  return s;
}

inline std::vector<const Violation*> of(const std::vector<Violation>& vs,
                                        std::string_view property) {
  std::vector<const Violation*> out;
  for (const auto& v : vs)
    if (v.property == property) out.push_back(&v);
  return out;
}
inline std::vector<const Violation*> of(const Report& r, std::string_view property) {
  return of(r.violations, property);
}

inline bool contains(const std::vector<uint32_t>& list, uint32_t x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// Whether some violation of `property` has `text` in its reason and names every listed
// triangle and vertex.
inline bool flags(const std::vector<Violation>& vs, std::string_view property,
                  std::string_view text, std::vector<uint32_t> triangles = {},
                  std::vector<uint32_t> vertices = {}) {
  for (const Violation* v : of(vs, property)) {
    if (v->reason.find(text) == std::string::npos) continue;
    bool all = true;
    for (auto t : triangles) all = all && contains(v->triangles, t);
    for (auto x : vertices) all = all && contains(v->vertices, x);
    if (all) return true;
  }
  return false;
}
inline bool flags(const Report& r, std::string_view property, std::string_view text,
                  std::vector<uint32_t> triangles = {}, std::vector<uint32_t> vertices = {}) {
  return flags(r.violations, property, text, std::move(triangles), std::move(vertices));
}

inline bool ran(const Report& r, std::string_view property) {
  return std::find(r.checked.begin(), r.checked.end(), property) != r.checked.end();
}

// The unit square, counter-clockwise from the origin.
inline std::vector<Point> unit_square() { return {{0, 0}, {1, 0}, {1, 1}, {0, 1}}; }

// A Delaunay triangulation of the points, for fixtures: sweep, then Lawson flips.
inline std::vector<Triangle> delaunay_of(const std::vector<Point>& pts) {
  auto t = sweep_triangulation(pts);
  make_delaunay(pts, t);
  return t;
}

}  // namespace circumspect::test
