#pragma once
// Catch2 (2.13) matchers that certify a mesh in a user's test, with the checkers of
// properties/check.h — the same call `circumspect check` makes:
//
//   REQUIRE_THAT(mesh, circumspect::IsDelaunayOf(input));
//   REQUIRE_THAT(mesh, circumspect::IsConstrainedDelaunayOf(pslg));
//   REQUIRE_THAT(mesh, circumspect::PassesCheck(pslg, {.kind = Expectation::quality,
//                                                      .min_angle_deg = 20}));
//
// On a failure the matcher's description lists the check's first violations, one line each,
// as the command prints them, then how many more there were. Header-only: CMake target
// circumspect::catch2 (links circumspect::properties and Catch2::Catch2).
//
// A matcher keeps the report of its last match() for describe(), which Catch2 calls after
// match() and caches: use one matcher object per assertion, as the factories invite.
// This header specializes Catch::StringMaker<circumspect::Mesh>, so a failing assertion prints
// the mesh's size rather than "{?}".

#include <catch2/catch.hpp>

#include <cstddef>
#include <string>
#include <utility>

#include "core/types.h"
#include "properties/check.h"

namespace circumspect {
namespace matchers {

class CheckMatcher : public Catch::MatcherBase<Mesh> {
 public:
  // How many violations describe() lists before it only counts the rest.
  static constexpr std::size_t kShown = 10;

  // `input` is copied: a matcher outlives the expression that made its input.
  CheckMatcher(Input input, properties::Expect expect, std::string claim)
      : input_(std::move(input)), expect_(expect), claim_(std::move(claim)) {}

  bool match(const Mesh& mesh) const override {
    report_ = properties::check(input_, mesh, expect_);
    matched_ = true;
    return report_.ok();
  }

  std::string describe() const override {
    std::string out = claim_ + " of the input (" + std::to_string(input_.points.size()) +
                      " points, " + std::to_string(input_.segments.size()) + " segments)";
    if (!matched_ || report_.ok()) return out;
    const auto& violations = report_.violations;
    out += "\n  but the " + std::string(properties::expectation_name(expect_.kind)) +
           " check found " + std::to_string(violations.size()) + " violation" +
           (violations.size() == 1 ? "" : "s") + ":";
    for (std::size_t i = 0; i < violations.size() && i < kShown; ++i)
      out += "\n    " + properties::describe(violations[i], expect_.index_base);
    if (violations.size() > kShown)
      out += "\n    ... and " + std::to_string(violations.size() - kShown) + " more";
    // A skipped property is not a violation, but it says why the list may be short.
    for (const auto& skipped : report_.skipped) out += "\n  skipped " + skipped;
    return out;
  }

  // The report of the last match(), for assertions on its details.
  const properties::Report& report() const { return report_; }

 private:
  Input input_;
  properties::Expect expect_;
  std::string claim_;
  mutable properties::Report report_;
  mutable bool matched_ = false;
};

}  // namespace matchers

// The mesh is a Delaunay triangulation of the input's points (`--expect dt`).
inline matchers::CheckMatcher IsDelaunayOf(Input input) {
  return {std::move(input), properties::Expect{}, "is a Delaunay triangulation"};
}

// The mesh is the constrained Delaunay triangulation of the PSLG (`--expect cdt`); `expect`
// may set keep_convex_hull (its kind is overridden).
inline matchers::CheckMatcher IsConstrainedDelaunayOf(Input pslg,
                                                      properties::Expect expect = {}) {
  expect.kind = properties::Expectation::cdt;
  return {std::move(pslg), expect, "is a constrained Delaunay triangulation"};
}

// Any expectation: conforming, quality with min-angle / max-area bounds, an index base.
inline matchers::CheckMatcher PassesCheck(Input input, properties::Expect expect) {
  return {std::move(input), expect,
          "passes the " + std::string(properties::expectation_name(expect.kind)) + " check"};
}

}  // namespace circumspect

namespace Catch {
template <>
struct StringMaker<circumspect::Mesh> {
  static std::string convert(const circumspect::Mesh& mesh) {
    return "mesh of " + std::to_string(mesh.vertices.size()) + " vertices, " +
           std::to_string(mesh.triangles.size()) + " triangles, " +
           std::to_string(mesh.segments.size()) + " segments";
  }
};
}  // namespace Catch
