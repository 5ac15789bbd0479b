#include "properties/context.h"

#include <algorithm>

#include "properties/violations.h"

namespace circumspect::properties::detail {

bool ConstraintChains::contains(uint32_t u, uint32_t v) const {
  return std::binary_search(edges.begin(), edges.end(), edge_key(u, v));
}

Context::Context(const Input& in, const Mesh& m, const Expect& e)
    : input(in),
      mesh(m),
      expect(e),
      pslg(e.kind != Expectation::dt),
      steiner_allowed(e.kind == Expectation::conforming || e.kind == Expectation::quality),
      steiner_at_crossings(e.kind == Expectation::cdt),
      points(analyze_points(in.points)) {}

std::vector<uint32_t> Context::vids(std::vector<uint32_t> vs) const {
  for (uint32_t& v : vs) v = vid(v);
  return vs;
}
std::vector<uint32_t> Context::tids(std::vector<uint32_t> ts) const {
  for (uint32_t& t : ts) t = tid(t);
  return ts;
}
std::string Context::num(uint64_t original) const { return index_text(original, base()); }
std::string Context::tri(uint32_t t) const { return tri_text(t, mesh.triangles[t], base()); }
std::string Context::vname(uint32_t v) const { return num(vid(v)); }
std::string Context::tname(uint32_t t) const { return tri(tid(t)); }
std::string Context::ename(uint32_t u, uint32_t v) const {
  return edge_text(vid(u), vid(v), base());
}
// Sorted by original number, which the base does not reorder.
std::string Context::sorted_ename(uint32_t u, uint32_t v) const {
  return edge_text(std::min(vid(u), vid(v)), std::max(vid(u), vid(v)), base());
}

const std::vector<uint32_t>& Context::hull() {
  if (!hull_) hull_ = convex_hull(input.points, points);
  return *hull_;
}

}  // namespace circumspect::properties::detail
