// min-angle and max-area: exact comparisons, including angles and areas exactly at the bound.
#include <catch2/catch.hpp>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

namespace {

Report quality(const Input& in, const Mesh& m, double angle, double area) {
  return properties::check(in, m, Expect{Expectation::quality, angle, area});
}

}  // namespace

TEST_CASE("min-angle flags an angle below the bound, exactly at 45 degrees",
          "[properties][min-angle]") {
  auto in = points_input({{0, 0}, {1, 0}, {0, 1}});
  Mesh m = mesh_of(in.points, {{0, 1, 2}});  // 90, 45, 45 degrees
  CHECK(quality(in, m, 45, 0).ok());         // equal is allowed
  CHECK(quality(in, m, 30, 0).ok());
  auto r = quality(in, m, std::nextafter(45.0, 90.0), 0);
  INFO(dump(r));
  CHECK(flags(r, "min-angle", "is below the bound", {0}));
}

TEST_CASE("min-angle decides a thin triangle and reports its vertex", "[properties][min-angle]") {
  auto in = points_input({{0, 0}, {10, 0}, {0, 1}});  // atan(0.1) = 5.7106 degrees at vertex 1
  Mesh m = mesh_of(in.points, {{0, 1, 2}});
  CHECK(quality(in, m, 5.71, 0).ok());
  auto r = quality(in, m, 5.72, 0);
  INFO(dump(r));
  CHECK(flags(r, "min-angle", "at vertex 1 is below", {0}, {1}));
  CHECK(ran(r, "min-angle"));
  CHECK_FALSE(ran(quality(in, m, 0, 0), "min-angle"));
}

TEST_CASE("max-area flags an area above the bound, exactly", "[properties][max-area]") {
  auto in = points_input({{0, 0}, {2, 0}, {0, 1}});  // area 1
  Mesh m = mesh_of(in.points, {{0, 1, 2}});
  CHECK(quality(in, m, 0, 1).ok());
  auto r = quality(in, m, 0, std::nextafter(1.0, 0.0));
  INFO(dump(r));
  CHECK(flags(r, "max-area", "above the bound", {0}, {0, 1, 2}));
  // One ulp of y above 1 makes 2·area = 2 + 2^-51: above a bound of exactly 1.
  auto in2 = points_input({{0, 0}, {2, 0}, {0, std::nextafter(1.0, 2.0)}});
  CHECK(flags(quality(in2, mesh_of(in2.points, {{0, 1, 2}}), 0, 1), "max-area", "above"));
  CHECK(quality(in2, mesh_of(in2.points, {{0, 1, 2}}), 0, std::nextafter(1.0, 2.0)).ok());
}

TEST_CASE("quality bounds out of range are rejected", "[properties][min-angle]") {
  auto in = points_input({{0, 0}, {1, 0}, {0, 1}});
  Mesh m = mesh_of(in.points, {{0, 1, 2}});
  CHECK_THROWS_AS(quality(in, m, -1, 0), std::invalid_argument);
  CHECK_THROWS_AS(quality(in, m, 180, 0), std::invalid_argument);
  CHECK_THROWS_AS(quality(in, m, 0, -1), std::invalid_argument);
}
