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

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"
#include "properties/flat_vector.h"

namespace circumspect::properties::detail {

inline constexpr uint32_t kNone = UINT32_MAX;

class Topology {
 public:
  Topology(std::span<const Triangle> triangles, std::size_t vertex_count);

  static uint32_t triangle_of(uint32_t h) { return h / 3; }
  static uint32_t next(uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static uint32_t prev(uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }
  uint32_t origin(uint32_t h) const { return triangles_[h / 3][h % 3]; }
  uint32_t dest(uint32_t h) const { return triangles_[h / 3][(h % 3 + 1) % 3]; }
  uint32_t apex(uint32_t h) const { return triangles_[h / 3][(h % 3 + 2) % 3]; }  // opposite h

  uint32_t twin(uint32_t h) const { return twin_[h]; }  // kNone on the boundary
  bool is_boundary(uint32_t h) const { return twin_[h] == kNone; }

  std::size_t halfedge_count() const { return halfedges_; }
  std::size_t vertex_count() const { return degree_.size(); }
  uint32_t degree(uint32_t v) const { return degree_[v]; }  // triangles at v
  // A half-edge leaving v — a boundary one when v has one — or kNone when no triangle uses v.
  uint32_t first_out(uint32_t v) const { return first_out_[v]; }

  // Groups of half-edges on one irregular edge (see above).
  const std::vector<std::vector<uint32_t>>& irregular() const { return irregular_; }

  // Level manifold: the half-edges leaving v, counter-clockwise from first_out(v).
  template <class F>
  void for_each_out(uint32_t v, F&& f) const {
    uint32_t h = first_out_[v];
    for (uint32_t steps = 0; h != kNone && steps < degree_[v]; ++steps) {
      f(h);
      h = twin_[prev(h)];  // prev(h) ends at v; its twin leaves v in the next triangle
    }
  }
  uint32_t find(uint32_t u, uint32_t v) const;  // the half-edge u→v, or kNone (level manifold)

 private:
  void match_bucket(uint64_t* first, uint64_t* last);

  std::span<const Triangle> triangles_;  // not owned
  std::size_t halfedges_;
  FlatVector<uint32_t> twin_, degree_, first_out_;
  std::vector<std::vector<uint32_t>> irregular_;
};

}  // namespace circumspect::properties::detail
