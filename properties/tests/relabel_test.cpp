// Metamorphic: renumbering a mesh's vertices (with its input's points), reordering its
// triangles and rotating each triangle's vertices must not change what check() finds, only the
// numbers it reports, which must follow the renumbering. This guards the internal renumbering
// of local_mesh.h: every reported number must be the caller's.
#include <catch2/catch.hpp>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

struct Case {
  const char* name;
  Input in;
  Mesh mesh;
  Expect expect;
};

struct Relabelled {
  Input in;
  Mesh mesh;
  std::vector<uint32_t> vertex, triangle;  // old number → new number
};

// A random renumbering that keeps input points among the first n (DESIGN.md: the mesh's first
// vertices are the input points), reorders triangles and rotates each one.
Relabelled relabel(const Input& in, const Mesh& m, std::mt19937_64& rng) {
  const std::size_t n = in.points.size(), V = m.vertices.size();
  Relabelled r;
  r.vertex.resize(V);
  std::iota(r.vertex.begin(), r.vertex.end(), 0);
  std::shuffle(r.vertex.begin(), r.vertex.begin() + std::min(n, V), rng);
  if (V > n) std::shuffle(r.vertex.begin() + n, r.vertex.end(), rng);
  r.in = in;
  for (std::size_t i = 0; i < n && i < V; ++i) r.in.points[r.vertex[i]] = in.points[i];
  for (auto& s : r.in.segments)
    for (auto& v : s)
      if (v < V) v = r.vertex[v];
  r.mesh.vertices.resize(V);
  for (std::size_t v = 0; v < V; ++v) r.mesh.vertices[r.vertex[v]] = m.vertices[v];
  r.triangle.resize(m.triangles.size());
  std::iota(r.triangle.begin(), r.triangle.end(), 0);
  std::shuffle(r.triangle.begin(), r.triangle.end(), rng);
  r.mesh.triangles.resize(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    Triangle tri = m.triangles[t];
    for (auto& v : tri) v = v < V ? r.vertex[v] : v;
    std::rotate(tri.begin(), tri.begin() + rng() % 3, tri.end());
    r.mesh.triangles[r.triangle[t]] = tri;
  }
  return r;
}

// Per property: how many violations, and all triangles and vertices they name.
struct Summary {
  std::size_t count = 0;
  std::set<uint32_t> triangles, vertices;
  bool operator==(const Summary&) const = default;
};

std::map<std::string, Summary> summarise(const Report& r, const std::vector<uint32_t>* vmap,
                                         const std::vector<uint32_t>* tmap) {
  std::map<std::string, Summary> out;
  for (const auto& v : r.violations) {
    Summary& s = out[v.property];
    ++s.count;
    for (auto t : v.triangles) s.triangles.insert(tmap ? (*tmap)[t] : t);
    if (v.property == "min-angle") continue;  // which corner is reported first depends on rotation
    for (auto x : v.vertices) s.vertices.insert(vmap ? (*vmap)[x] : x);
  }
  return out;
}

std::vector<Case> cases() {
  std::vector<Case> cs;
  auto sq = unit_square();
  cs.push_back({"clockwise", points_input(sq), mesh_of(sq, {{0, 2, 1}, {0, 2, 3}}), {}});
  cs.push_back({"repeated", points_input(sq), mesh_of(sq, {{0, 1, 2}, {0, 2, 3}, {1, 2, 0}}), {}});
  std::vector<Point> kite = {{0, 0}, {2, -1}, {4, 0}, {2, 1}};
  cs.push_back({"flipped", points_input(kite), mesh_of(kite, {{0, 1, 2}, {0, 2, 3}}), {}});
  std::vector<Point> gap = {{0, 0}, {10, 0}, {5, 10}, {4, 3}, {6, 3}, {5, 4.5}};
  auto g = delaunay_of(gap);
  std::erase_if(g, [](const Triangle& t) { return t[0] > 2 && t[1] > 2 && t[2] > 2; });
  cs.push_back({"gap", points_input(gap), mesh_of(gap, g), {}});
  cs.push_back({"gap cdt", points_input(gap), mesh_of(gap, g), {Expectation::cdt, 0, 0}});
  std::vector<Point> bow = {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}};
  cs.push_back({"bow-tie", points_input(bow), mesh_of(bow, {{0, 1, 2}, {2, 3, 4}}), {}});
  std::vector<Point> hull = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}};
  cs.push_back(
      {"missing hull vertex", points_input(hull), mesh_of(hull, {{0, 1, 2}, {0, 2, 4}}), {}});
  Input seg{{{0, 0}, {2, 1}, {4, 1}, {6, 0}, {2, -1}, {4, -1}}, {{0, 3}}, {}};
  cs.push_back({"crossed segment",
                seg,
                mesh_of(seg.points, delaunay_of(seg.points)),
                {Expectation::cdt, 0, 0, true}});
  Input hole{{{0, 0}, {6, 0}, {6, 6}, {0, 6}, {2, 2}, {4, 2}, {4, 4}, {2, 4}},
             {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}},
             {{3, 2.5}}};
  cs.push_back({"hole kept",
                hole,
                mesh_of(hole.points, delaunay_of(hole.points)),
                {Expectation::cdt, 0, 0}});
  std::vector<Point> thin = {{0, 0}, {10, 0}, {0, 1}, {10, 1}};
  cs.push_back({"quality",
                points_input(thin),
                mesh_of(thin, {{0, 1, 2}, {1, 3, 2}}),
                {Expectation::quality, 20, 1}});
  Mesh grid = jittered_grid(12, 9, 0.15, 3);
  for (std::size_t t = 0; t < grid.triangles.size(); t += 7)
    std::swap(grid.triangles[t][1], grid.triangles[t][2]);
  cs.push_back({"grid with clockwise triangles", points_input(grid.vertices), grid, {}});
  return cs;
}

}  // namespace

TEST_CASE("reports follow any renumbering of vertices and triangles", "[properties][check]") {
  std::mt19937_64 rng(31);
  for (const Case& c : cases()) {
    INFO(c.name);
    Report base = properties::check(c.in, c.mesh, c.expect);
    REQUIRE_FALSE(base.ok());
    for (int trial = 0; trial < 5; ++trial) {
      Relabelled r = relabel(c.in, c.mesh, rng);
      Report again = properties::check(r.in, r.mesh, c.expect);
      INFO(dump(base) << "--- relabelled:\n" << dump(again));
      CHECK(summarise(base, &r.vertex, &r.triangle) == summarise(again, nullptr, nullptr));
      CHECK(base.checked == again.checked);
    }
  }
}
