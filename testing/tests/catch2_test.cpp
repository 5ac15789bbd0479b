// The Catch2 matchers (testing/catch2.h): they accept what the checkers certify, reject what
// they flag, and say why in their description.

#include "testing/catch2.h"

#include <string>

namespace circumspect {
namespace {

using properties::Expect;
using properties::Expectation;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

// A kite: of its two diagonals, 1-3 is Delaunay and 0-2 is not (vertex 3 lies strictly inside
// the circle through 0, 1, 2: centre (2, 1.5), radius 2.5).
Input kite() { return Input{{{0, 0}, {2, -1}, {4, 0}, {2, 1}}, {}, {}}; }
Mesh kite_mesh(const Input& input, bool delaunay_diagonal) {
  Mesh mesh{input.points, {}, {}};
  if (delaunay_diagonal)
    mesh.triangles = {{0, 1, 3}, {1, 2, 3}};
  else
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

// The kite as a PSLG: its boundary and the non-Delaunay diagonal 0-2 as segments, so that the
// mesh with that diagonal is its constrained Delaunay triangulation.
Input kite_pslg() {
  Input pslg = kite();
  pslg.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}};
  return pslg;
}

TEST_CASE("IsDelaunayOf accepts a Delaunay mesh and says only what it claims", "[testing]") {
  const Input input = kite();
  const Mesh mesh = kite_mesh(input, true);
  REQUIRE_THAT(mesh, IsDelaunayOf(input));

  const auto matcher = IsDelaunayOf(input);
  REQUIRE(matcher.match(mesh));
  CHECK_THAT(matcher.describe(),
             Equals("is a Delaunay triangulation of the input (4 points, 0 segments)"));
}

TEST_CASE("IsDelaunayOf rejects the wrong diagonal and names the violation", "[testing]") {
  const Input input = kite();
  const Mesh mesh = kite_mesh(input, false);
  REQUIRE_THAT(mesh, !IsDelaunayOf(input));

  const auto matcher = IsDelaunayOf(input);
  REQUIRE_FALSE(matcher.match(mesh));
  REQUIRE(matcher.report().violations.size() == 1);
  const std::string text = matcher.describe();
  CHECK_THAT(text, Contains("but the dt check found 1 violation:"));
  // The line `circumspect check` prints for it.
  CHECK_THAT(text, Contains("\n    " + properties::describe(matcher.report().violations[0])));
  CHECK_THAT(text, Contains("\n    delaunay: triangles 0,1"));
}

TEST_CASE("IsConstrainedDelaunayOf: a constraint makes the wrong diagonal right", "[testing]") {
  const Input pslg = kite_pslg();
  const Mesh with_segment = kite_mesh(pslg, false);
  REQUIRE_THAT(with_segment, IsConstrainedDelaunayOf(pslg));
  REQUIRE_THAT(with_segment, !IsDelaunayOf(pslg));

  // The Delaunay diagonal crosses segment 0-2, which is then missing.
  const auto matcher = IsConstrainedDelaunayOf(pslg);
  REQUIRE_FALSE(matcher.match(kite_mesh(pslg, true)));
  const std::string text = matcher.describe();
  CHECK_THAT(text, Contains("constrained Delaunay triangulation of the input (4 points, 5 "
                            "segments)\n  but the cdt check found"));
  CHECK_THAT(text, Contains("\n    constraints: "));
}

TEST_CASE("PassesCheck holds a mesh to a min-angle bound", "[testing]") {
  // Every angle of the Delaunay kite is at least 2·atan(1/2) ≈ 53.13°.
  const Input input = kite();
  const Mesh mesh = kite_mesh(input, true);
  // The form catch2.h shows: designated initializers straight into the parameter.
  REQUIRE_THAT(mesh, PassesCheck(input, {.kind = Expectation::dt, .min_angle_deg = 53}));

  const auto matcher = PassesCheck(input, Expect{.kind = Expectation::dt, .min_angle_deg = 54});
  REQUIRE_FALSE(matcher.match(mesh));
  CHECK_THAT(matcher.describe(), Contains("passes the dt check of the input"));
  CHECK_THAT(matcher.describe(), Contains("\n    min-angle: "));
}

TEST_CASE("A matcher lists the first violations, counts the rest and shows the user's numbers",
          "[testing]") {
  // A 4×4 lattice with every triangle clockwise: one `valid` violation per triangle.
  Input input;
  for (int y = 0; y <= 4; ++y)
    for (int x = 0; x <= 4; ++x) input.points.push_back({double(x), double(y)});
  Mesh mesh{input.points, {}, {}};
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      const uint32_t a = 5 * y + x, b = a + 1, c = a + 6, d = a + 5;
      mesh.triangles.push_back({a, c, b});
      mesh.triangles.push_back({a, d, c});
    }
  const auto matcher = PassesCheck(input, Expect{.kind = Expectation::dt, .index_base = 1});
  REQUIRE_FALSE(matcher.match(mesh));
  const auto& violations = matcher.report().violations;
  REQUIRE(violations.size() > matcher.kShown);
  const std::string text = matcher.describe();
  CHECK_THAT(text, Contains("\n    " + properties::describe(violations[matcher.kShown - 1], 1) +
                            "\n    ... and " +
                            std::to_string(violations.size() - matcher.kShown) + " more"));
  CHECK_THAT(text, !Contains(properties::describe(violations[matcher.kShown], 1)));
  // Adjacency cannot be derived from clockwise triangles: the later layers say they did not run.
  CHECK_THAT(text, Contains("\n  skipped "));
}

TEST_CASE("A failing assertion prints the mesh's size", "[testing]") {
  const Input input = kite();
  CHECK(Catch::Detail::stringify(kite_mesh(input, true)) ==
        "mesh of 4 vertices, 2 triangles, 0 segments");
}

}  // namespace
}  // namespace circumspect
