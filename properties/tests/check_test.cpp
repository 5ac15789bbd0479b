// check(): expectations select properties, layers skip what cannot run, and correct meshes of
// larger and degenerate inputs pass.
#include <catch2/catch.hpp>
#include <chrono>
#include <iostream>
#include <random>

#include "properties/tests/fixtures.h"

using namespace circumspect;
using namespace circumspect::test;

TEST_CASE("parse_expectation knows the four expectations", "[properties][check]") {
  using properties::parse_expectation;
  CHECK(parse_expectation("dt") == Expectation::dt);
  CHECK(parse_expectation("cdt") == Expectation::cdt);
  CHECK(parse_expectation("conforming") == Expectation::conforming);
  CHECK(parse_expectation("quality") == Expectation::quality);
  CHECK_THROWS_AS(parse_expectation("DT"), std::invalid_argument);
  CHECK_THROWS_AS(parse_expectation(""), std::invalid_argument);
  for (auto k : {Expectation::dt, Expectation::cdt, Expectation::conforming, Expectation::quality})
    CHECK(parse_expectation(properties::expectation_name(k)) == k);
}

TEST_CASE("each expectation runs its properties", "[properties][check]") {
  auto in = points_input(unit_square());
  Mesh m = mesh_of(in.points, {{0, 1, 2}, {0, 2, 3}});
  using V = std::vector<std::string>;
  CHECK(check_as(in, m, Expectation::dt).checked ==
        V{"valid", "vertices", "euler", "hull", "delaunay"});
  CHECK(check_as(in, m, Expectation::cdt).checked ==
        V{"valid", "vertices", "euler", "constraints", "domain", "constrained-delaunay"});
  CHECK(check_as(in, m, Expectation::conforming).checked ==
        V{"valid", "vertices", "euler", "constraints", "domain", "delaunay"});
  auto q = properties::check(in, m, Expect{Expectation::quality, 20, 1});
  CHECK(q.checked == V{"valid", "vertices", "euler", "constraints", "domain",
                       "constrained-delaunay", "min-angle", "max-area"});
  CHECK(q.ok());
}

TEST_CASE("a badly broken mesh reports a capped number of violations", "[properties][check]") {
  Mesh m = jittered_grid(40, 40, 0.1, 1);
  Input in = points_input(m.vertices);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);  // every triangle clockwise
  auto r = check_as(in, m);
  auto valid = of(r, "valid");
  CHECK(valid.size() == 101);
  CHECK(valid.back()->reason == "... and 3100 more");
}

TEST_CASE("correct meshes of random and degenerate inputs pass", "[properties][check]") {
  SECTION("uniform random points") {
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Point> p(3000);
    for (auto& q : p) q = {u(rng), u(rng)};
    auto in = points_input(p);
    auto r = check_as(in, mesh_of(p, delaunay_of(p)));
    INFO(dump(r));
    CHECK(r.ok());
  }
  SECTION("random lattice points with duplicates, scaled by 2^k") {
    std::mt19937_64 rng(29);
    for (int k : {-1070, -300, 0, 400, 1000}) {
      std::uniform_int_distribution<int> coord(0, 12);
      std::vector<Point> p(200);
      for (auto& q : p) q = {std::ldexp(coord(rng), k), std::ldexp(coord(rng), k)};
      auto in = points_input(p);
      auto r = check_as(in, mesh_of(p, delaunay_of(p)));
      INFO("k = " << k << "\n" << dump(r));
      CHECK(r.ok());
    }
  }
  SECTION("a jittered grid") {
    Mesh m = jittered_grid(150, 120, 0.15, 5);
    auto r = check_as(points_input(m.vertices), m);
    INFO(dump(r));
    CHECK(r.ok());
  }
}

// Not part of the suite (hidden tag): the timing the benchmark target is about.
TEST_CASE("timing: dt check of a 10^6-point jittered grid", "[.perf]") {
  Mesh m = jittered_grid(1000, 1000, 0.15, 9);
  Input in = points_input(m.vertices);
  auto start = std::chrono::steady_clock::now();
  auto r = check_as(in, m);
  auto seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << m.vertices.size() << " points, " << m.triangles.size() << " triangles: dt check "
            << seconds << " s\n";
  CHECK(r.ok());
}
