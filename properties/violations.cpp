#include "properties/violations.h"

#include <utility>

namespace circumspect::properties::detail {

void Violations::add(const std::string& property, std::vector<uint32_t> triangles,
                     std::vector<uint32_t> vertices, std::string reason) {
  if (counts_[property]++ >= kCap) return;
  list_.push_back({property, std::move(triangles), std::move(vertices), std::move(reason)});
}

std::size_t Violations::count(const std::string& property) const {
  auto it = counts_.find(property);
  return it == counts_.end() ? 0 : it->second;
}

std::vector<Violation> Violations::take() {
  for (const auto& [property, n] : counts_)
    if (n > kCap)
      list_.push_back({property, {}, {}, "... and " + std::to_string(n - kCap) + " more"});
  counts_.clear();
  return std::move(list_);
}

// 64-bit sum: a corner read as UINT32_MAX (an out-of-range index) stays exact in base 1.
std::string index_text(uint64_t index, unsigned base) { return std::to_string(index + base); }

std::string tri_text(uint32_t t, const Triangle& tri, unsigned base) {
  return "triangle " + index_text(t, base) + " (" + index_text(tri[0], base) + ", " +
         index_text(tri[1], base) + ", " + index_text(tri[2], base) + ")";
}

std::string edge_text(uint32_t a, uint32_t b, unsigned base) {
  return "edge (" + index_text(a, base) + ", " + index_text(b, base) + ")";
}

}  // namespace circumspect::properties::detail
