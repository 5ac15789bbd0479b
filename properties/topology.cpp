#include "properties/topology.h"

#include <algorithm>
#include <stdexcept>

namespace circumspect::properties::detail {

Topology::Topology(std::span<const Triangle> triangles, std::size_t vertex_count,
                   std::span<const uint32_t> primary)
    : triangles_(triangles),
      primary_(primary),
      halfedges_(3 * triangles.size()),
      twin_(3 * triangles.size()),
      degree_(vertex_count, 0),
      first_out_(vertex_count, kNone) {
  if (triangles.size() >= (uint32_t(1) << 29)) throw std::length_error("too many triangles");
  const uint32_t T = triangles.size();
  // Counting sort of the half-edges by the smaller endpoint of their edge. Each entry packs the
  // larger endpoint, the half-edge and whether it runs from the smaller endpoint.
  FlatVector<uint32_t> begin(vertex_count + 1, 0);
  for (const Triangle& t : triangles)
    for (uint32_t k = 0; k < 3; ++k) ++begin[std::min(t[k], t[(k + 1) % 3]) + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) begin[v + 1] += begin[v];
  FlatVector<uint64_t> bucket(halfedges_);
  {
    FlatVector<uint32_t> cursor(begin.begin(), begin.end() - 1);
    for (uint32_t t = 0; t < T; ++t)
      for (uint32_t k = 0; k < 3; ++k) {
        uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
        uint64_t entry = (uint64_t(std::max(a, b)) << 32) | (uint64_t(3 * t + k) << 1) | (a < b);
        bucket[cursor[std::min(a, b)]++] = entry;
      }
  }
  for (std::size_t v = 0; v < vertex_count; ++v)
    match_bucket(bucket.data() + begin[v], bucket.data() + begin[v + 1]);
  for (uint32_t h = 0; h < halfedges_; ++h) {
    uint32_t v = corner(h);
    ++degree_[v];
    if (twin_[h] == kNone && first_out_[v] != kNone && twin_[first_out_[v]] == kNone)
      multi_boundary_.push_back(v);  // a second boundary half-edge leaves v
    if (first_out_[v] == kNone || twin_[h] == kNone) first_out_[v] = h;
  }
  std::sort(multi_boundary_.begin(), multi_boundary_.end());
  multi_boundary_.erase(std::unique(multi_boundary_.begin(), multi_boundary_.end()),
                        multi_boundary_.end());
  for (uint32_t v = 0; v < primary_.size(); ++v)
    if (primary_[v] != v) copies_.push_back({primary_[v], v});
  std::sort(copies_.begin(), copies_.end());
}

// One bucket: the half-edges whose edge has the same smaller endpoint; sorted by the larger,
// equal ones are the half-edges of one edge.
void Topology::match_bucket(uint64_t* first, uint64_t* last) {
  // An empty bucket may be a null range (a mesh with no triangles): `first + 1` would be UB.
  if (last - first < 1) return;
  if (last - first > 24) {
    std::sort(first, last);
  } else {  // typical buckets hold about six half-edges: insertion sort
    for (uint64_t* i = first + 1; i < last; ++i)
      for (uint64_t* j = i; j > first && *(j - 1) > *j; --j) std::swap(*(j - 1), *j);
  }
  auto half = [](uint64_t e) { return uint32_t(e) >> 1; };
  auto forward = [](uint64_t e) { return (e & 1) != 0; };
  for (uint64_t* i = first; i < last;) {
    uint64_t* j = i + 1;
    while (j < last && (*j >> 32) == (*i >> 32)) ++j;
    for (uint64_t* k = i; k < j; ++k) twin_[half(*k)] = kNone;
    if (j - i == 2 && forward(i[0]) != forward(i[1])) {
      twin_[half(i[0])] = half(i[1]);
      twin_[half(i[1])] = half(i[0]);
    } else if (j - i >= 2) {
      std::vector<uint32_t> group;
      for (uint64_t* k = i; k < j; ++k) group.push_back(half(*k));
      // Twin one opposite pair, so that adjacency is as complete as it can be.
      for (uint64_t* k = i + 1; k < j; ++k)
        if (forward(*k) != forward(*i)) {
          twin_[half(*i)] = half(*k);
          twin_[half(*k)] = half(*i);
          break;
        }
      irregular_.push_back(std::move(group));
    }
    i = j;
  }
}

uint32_t Topology::find(uint32_t u, uint32_t v) const {
  uint32_t found = kNone;
  for_each_out(u, [&](uint32_t h) {
    if (dest(h) == v) found = h;
  });
  return found;
}

std::vector<std::vector<std::vector<uint32_t>>> open_fans(const Topology& topo,
                                                          std::span<const uint32_t> vertices) {
  std::vector<std::vector<std::vector<uint32_t>>> fans(vertices.size());
  if (vertices.empty()) return fans;
  for (uint32_t h = 0; h < topo.halfedge_count(); ++h) {
    if (!topo.is_boundary(h)) continue;
    auto it = std::lower_bound(vertices.begin(), vertices.end(), topo.corner(h));
    if (it == vertices.end() || *it != topo.corner(h)) continue;
    std::vector<uint32_t> fan;
    const uint32_t v = topo.corner(h);
    // Each step enters a new triangle of v's, so degree(v) steps bound a sound walk.
    for (uint32_t g = h; g != kNone && fan.size() < topo.degree(v);
         g = topo.twin(Topology::prev(g)))
      fan.push_back(g);
    fans[it - vertices.begin()].push_back(std::move(fan));
  }
  return fans;
}

}  // namespace circumspect::properties::detail
