#pragma once
// Internal: collects violations with a per-property cap, so a badly broken mesh of a million
// triangles yields a readable report (the first 100 of each property, then a count).

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "properties/check.h"

namespace circumspect::properties::detail {

class Violations {
 public:
  static constexpr std::size_t kCap = 100;

  void add(const std::string& property, std::vector<uint32_t> triangles,
           std::vector<uint32_t> vertices, std::string reason);
  std::size_t count(const std::string& property) const;  // including those over the cap
  // Whether the next violation of `property` will be listed (not only counted): callers skip
  // building expensive detail when it will not be.
  bool wants(const std::string& property) const { return count(property) < kCap; }
  // The collected violations, with one "… and N more" summary per capped property.
  std::vector<Violation> take();

 private:
  std::vector<Violation> list_;
  std::map<std::string, std::size_t> counts_;
};

// Helpers for one-line reasons. Indices are 0-based (as in Mesh) and are written as the user's
// files number them: `base` is Expect::index_base. The base is a required argument so that no
// reason can print an index without deciding its numbering.
std::string index_text(uint64_t index, unsigned base);             // "17" for 16 in base 1
std::string tri_text(uint32_t t, const Triangle& tri, unsigned base);  // "triangle 5 (17, 3, 8)"
std::string edge_text(uint32_t a, uint32_t b, unsigned base);          // "edge (17, 3)"

}  // namespace circumspect::properties::detail
