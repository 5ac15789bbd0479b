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

std::string tri_text(uint32_t t, const Triangle& tri) {
  return "triangle " + std::to_string(t) + " (" + std::to_string(tri[0]) + ", " +
         std::to_string(tri[1]) + ", " + std::to_string(tri[2]) + ")";
}

std::string edge_text(uint32_t a, uint32_t b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

}  // namespace circumspect::properties::detail
