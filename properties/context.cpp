#include "properties/context.h"

#include <algorithm>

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
      points(analyze_points(in.points)) {}

const std::vector<uint32_t>& Context::hull() {
  if (!hull_) hull_ = convex_hull(input.points, points);
  return *hull_;
}

}  // namespace circumspect::properties::detail
