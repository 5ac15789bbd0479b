// describe(): a violation as one line of `circumspect check`'s output (CLI.md), shared by the
// command and the Catch2 matchers (testing/catch2.h) so that both read the same.

#include "properties/check.h"

namespace circumspect::properties {

std::string describe(const Violation& violation, unsigned index_base) {
  std::string out = violation.property + ":";
  auto list = [&](const char* what, const std::vector<uint32_t>& ids) {
    if (ids.empty()) return;
    out += std::string(" ") + what;
    for (std::size_t i = 0; i < ids.size(); ++i)
      out += (i ? "," : " ") + std::to_string(uint64_t{ids[i]} + index_base);
  };
  list("triangles", violation.triangles);
  list("vertices", violation.vertices);
  return out + ": " + violation.reason;
}

}  // namespace circumspect::properties
