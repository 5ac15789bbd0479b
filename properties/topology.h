#pragma once
// Internal: the adjacency of a triangle list, derived from the list alone.
//
// Half-edge h = 3t + k of triangle t runs from triangles[t][k] to triangles[t][(k+1) % 3]; for a
// counter-clockwise triangle its triangle lies on its left. Twins are matched by bucketing every
// half-edge under the smaller endpoint of its edge (a counting sort) and sorting each bucket by
// the other endpoint: equal neighbours are the half-edges of one edge. Flat arrays only, no
// per-edge allocation, O(H) plus the small per-vertex sorts. The buckets follow vertex numbers,
// so locality is the caller's (check() passes the renumbered mesh of local_mesh.h).
//
// An edge whose half-edges are not a single boundary half-edge or one opposite pair (a directed
// edge used twice, or three or more triangles on it) is "irregular": listed in irregular(), with
// at most one opposite pair of it twinned. The structure check reports those.
//
// Preconditions: every index < vertex_count and no triangle repeats a vertex (layer 1 of
// check.h); fewer than 2^29 triangles (std::length_error otherwise). for_each_out() and find()
// also need single fans (level manifold).
//
// Split vertices (PSLGs whose kept regions touch at a vertex, valid.cpp): the triangle list may
// name several copies of one vertex, one per fan; `primary` maps every vertex number (copies
// included) to the vertex it copies (itself for an original; empty: no copies). Twins, degrees,
// first_out() and the corners corner()/corner_dest() are per copy, so every copy has a single fan
// and the boundary is traced per copy. origin(), dest() and apex() name the primary vertex, and
// for_each_out() and find() walk the fans of every copy of a vertex: to the checkers that follow
// edges (constraints, delaunay, domain) a vertex is one point with several fans.

#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/types.h"
#include "properties/flat_vector.h"

namespace circumspect::properties::detail {

inline constexpr uint32_t kNone = UINT32_MAX;

class Topology {
 public:
  Topology(std::span<const Triangle> triangles, std::size_t vertex_count,
           std::span<const uint32_t> primary = {});

  static uint32_t triangle_of(uint32_t h) { return h / 3; }
  static uint32_t next(uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static uint32_t prev(uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }
  // The corner as the triangle list names it (a copy, when vertices are split).
  uint32_t corner(uint32_t h) const { return triangles_[h / 3][h % 3]; }
  uint32_t corner_dest(uint32_t h) const { return triangles_[h / 3][(h % 3 + 1) % 3]; }
  uint32_t primary(uint32_t v) const { return primary_.empty() ? v : primary_[v]; }
  uint32_t origin(uint32_t h) const { return primary(corner(h)); }
  uint32_t dest(uint32_t h) const { return primary(corner_dest(h)); }
  uint32_t apex(uint32_t h) const { return primary(triangles_[h / 3][(h % 3 + 2) % 3]); }

  uint32_t twin(uint32_t h) const { return twin_[h]; }  // kNone on the boundary
  bool is_boundary(uint32_t h) const { return twin_[h] == kNone; }

  std::size_t halfedge_count() const { return halfedges_; }
  std::size_t vertex_count() const { return degree_.size(); }
  uint32_t degree(uint32_t v) const { return degree_[v]; }  // triangles at v (this copy)
  // A half-edge leaving v — a boundary one when v has one — or kNone when no triangle uses v.
  uint32_t first_out(uint32_t v) const { return first_out_[v]; }

  // Groups of half-edges on one irregular edge (see above).
  const std::vector<std::vector<uint32_t>>& irregular() const { return irregular_; }

  // The vertices (by corner number) whose boundary half-edges leaving them number more than
  // one: the candidates for a bow-tie (their triangles form several fans). Ascending.
  const std::vector<uint32_t>& multi_boundary() const { return multi_boundary_; }

  // Whether primary vertex v has copies.
  bool is_split(uint32_t v) const {
    return !copies_.empty() &&
           std::binary_search(copies_.begin(), copies_.end(), std::pair{v, uint32_t(0)},
                              [](const auto& x, const auto& y) { return x.first < y.first; });
  }

  // Level manifold: the half-edges leaving v, counter-clockwise from first_out(v), then those
  // leaving each further copy of v (split vertices), fan by fan.
  template <class F>
  void for_each_out(uint32_t v, F&& f) const {
    v = primary(v);
    walk_fan(v, f);
    if (copies_.empty()) return;
    auto it = std::lower_bound(copies_.begin(), copies_.end(), std::pair{v, uint32_t(0)});
    for (; it != copies_.end() && it->first == v; ++it) walk_fan(it->second, f);
  }
  uint32_t find(uint32_t u, uint32_t v) const;  // the half-edge u→v, or kNone (level manifold)

 private:
  void match_bucket(uint64_t* first, uint64_t* last);
  template <class F>
  void walk_fan(uint32_t v, F& f) const {
    uint32_t h = first_out_[v];
    for (uint32_t steps = 0; h != kNone && steps < degree_[v]; ++steps) {
      f(h);
      h = twin_[prev(h)];  // prev(h) ends at v; its twin leaves v in the next triangle
    }
  }

  std::span<const Triangle> triangles_;  // not owned
  std::span<const uint32_t> primary_;    // not owned; empty when no vertex is split
  std::vector<std::pair<uint32_t, uint32_t>> copies_;  // (primary, copy), sorted
  std::vector<uint32_t> multi_boundary_;
  std::size_t halfedges_;
  FlatVector<uint32_t> twin_, degree_, first_out_;
  std::vector<std::vector<uint32_t>> irregular_;
};

// Every edge regular (no irregular()): for each of `vertices` (corner numbers, ascending), its
// open fans, each the half-edges leaving it counter-clockwise from a boundary one up to the last
// triangle before a boundary. Their sizes sum to degree(v) exactly when v has no closed fan.
// One pass over the half-edges, then the fans' own walks.
std::vector<std::vector<std::vector<uint32_t>>> open_fans(const Topology& topology,
                                                          std::span<const uint32_t> vertices);

}  // namespace circumspect::properties::detail
