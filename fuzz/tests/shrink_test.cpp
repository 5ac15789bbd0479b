// The shrinker must keep the failure (every result still satisfies the predicate), make it small
// (a planted 4-point failure among 200 points comes back as those 4; real Naive-kernel failures
// come back at 8 points or fewer), simplify coordinates only where the failure allows, renumber
// segments, respect its budget, and write snippets whose doubles read back bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz/generators.h"
#include "fuzz/shrink.h"
#include "oracle/exact.h"
#include "properties/check.h"
#include "registry/registry.h"

using namespace circumspect;

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

bool same_input(const Input& a, const Input& b) {
  const auto same_points = [](const std::vector<Point>& p, const std::vector<Point>& q) {
    return std::equal(p.begin(), p.end(), q.begin(), q.end(), [](const Point& u, const Point& v) {
      return same_bits(u.x, v.x) && same_bits(u.y, v.y);
    });
  };
  return a.segments == b.segments && same_points(a.points, b.points) &&
         same_points(a.holes, b.holes);
}

// --- "contains 4 exactly cocircular points" ----------------------------------------------------

// Four distinct points on one circle (so no three collinear), by the oracle: O(n^4), for small n.
bool cocircular_quadruple_by_oracle(const std::vector<Point>& p) {
  const std::size_t n = p.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        if (oracle::orient2d(p[a], p[b], p[c]) == 0) continue;
        for (std::size_t d = c + 1; d < n; ++d)
          if (oracle::incircle(p[a], p[b], p[c], p[d]) == 0) return true;
      }
  return false;
}

constexpr double integer_limit = 0x1p19;

bool small_integers(const std::vector<Point>& p) {
  return std::all_of(p.begin(), p.end(), [](const Point& q) {
    return std::fabs(q.x) < integer_limit && std::fabs(q.y) < integer_limit &&
           q.x == std::trunc(q.x) && q.y == std::trunc(q.y);
  });
}

// The same question for integer coordinates below 2^19, decided in __int128 (the oracle costs
// about 30 ns a quadruple, too slow for the thousands of 100-point candidates ddmin tries). With
// d' = d - a, the lifted determinant det[b' c' d'] of rows (x, y, x²+y²) is incircle's, and
// dx·P + dy·Q + wd·R with P, Q below 2^62 and R below 2^41: every product fits.
bool cocircular_quadruple_in_integers(const std::vector<Point>& p) {
  using i128 = __int128;
  const std::size_t n = p.size();
  std::vector<int64_t> x(n), y(n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t k = a; k < n; ++k) {
      x[k] = static_cast<int64_t>(p[k].x - p[a].x);
      y[k] = static_cast<int64_t>(p[k].y - p[a].y);
    }
    for (std::size_t b = a + 1; b < n; ++b) {
      const int64_t wb = x[b] * x[b] + y[b] * y[b];
      for (std::size_t c = b + 1; c < n; ++c) {
        const int64_t R = x[b] * y[c] - y[b] * x[c];
        if (R == 0) continue;  // collinear (or a repeated point): no circle
        const int64_t wc = x[c] * x[c] + y[c] * y[c];
        const int64_t P = y[b] * wc - wb * y[c], Q = wb * x[c] - x[b] * wc;
        for (std::size_t d = c + 1; d < n; ++d) {
          const int64_t wd = x[d] * x[d] + y[d] * y[d];
          if (i128{x[d]} * P + i128{y[d]} * Q + i128{wd} * R == 0) return true;
        }
      }
    }
  }
  return false;
}

bool has_cocircular_quadruple(const Input& in) {
  // A repeated point would sit on every circle through its copy: count distinct points only.
  std::vector<Point> p = in.points;
  std::sort(p.begin(), p.end(),
            [](const Point& u, const Point& v) { return u.x != v.x ? u.x < v.x : u.y < v.y; });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  return small_integers(p) ? cocircular_quadruple_in_integers(p)
                           : cocircular_quadruple_by_oracle(p);
}

// Random integer points in [-2^18, 2^18)^2: an exactly cocircular quadruple among a few hundred
// of them is vanishingly unlikely (the test checks the fast path against the oracle).
std::vector<Point> random_integer_points(std::mt19937_64& rng, std::size_t n) {
  std::vector<Point> points;
  for (std::size_t i = 0; i < n; ++i)
    points.push_back({double(int64_t(rng() % (1u << 19)) - (1 << 18)),
                      double(int64_t(rng() % (1u << 19)) - (1 << 18))});
  return points;
}

// Inserts at random places 4 points of the lattice circle of radius 32045 (one from each quarter
// of its points), moved by a random integer offset (coordinates stay below 2^19).
void plant_cocircular(std::mt19937_64& rng, Input& in) {
  static const std::vector<Point> circle = fuzz::lattice_circle(32045);
  const Point offset = random_integer_points(rng, 1)[0];
  const std::size_t quarter = circle.size() / 4;
  for (std::size_t i = 0; i < 4; ++i) {
    const Point q = circle[i * quarter + rng() % quarter];
    const auto at = static_cast<std::ptrdiff_t>(rng() % (in.points.size() + 1));
    in.points.insert(in.points.begin() + at, Point{q.x + offset.x, q.y + offset.y});
  }
}

Input planted_cocircular(uint64_t seed, std::size_t random_points = 196) {
  std::mt19937_64 rng(seed);
  Input in;
  in.points = random_integer_points(rng, random_points);
  plant_cocircular(rng, in);
  return in;
}

// --- A real failure: a dt implementation with the Naive kernel ----------------------------------

// How a run of `impl` fails: it threw, or it violated these properties (in check's order);
// nullopt when it passed.
struct Failure {
  bool threw = false;
  std::vector<std::string> properties;
};

std::optional<Failure> run_naive(const Implementation& impl, const Input& in) {
  Options naive;
  naive.kernel = Kernel::naive;
  Failure failure;
  try {
    const Mesh mesh = impl.triangulate(in, naive);
    for (const auto& v : properties::check(in, mesh, {}).violations)
      failure.properties.push_back(v.property);
    if (failure.properties.empty()) return std::nullopt;
  } catch (const std::exception&) {
    failure.threw = true;
  }
  return failure;
}

// "Fails the same way": throws again when the original threw, else violates the original's
// first violated property.
fuzz::StillFails same_failure(const Implementation& impl, const Failure& original) {
  return [&impl, original](const Input& candidate) {
    const std::optional<Failure> now = run_naive(impl, candidate);
    if (!now) return false;
    if (original.threw) return now->threw;
    const auto& p = now->properties;
    return std::find(p.begin(), p.end(), original.properties.front()) != p.end();
  };
}

}  // namespace

TEST_CASE("a planted cocircular quadruple among 200 points shrinks to exactly those 4",
          "[fuzz][shrink]") {
  // The fast integer path must agree with the oracle, or the test would prove nothing.
  for (uint64_t seed : {1, 2}) {
    const Input small = planted_cocircular(seed, 36);
    CHECK(cocircular_quadruple_by_oracle(small.points));
    CHECK(cocircular_quadruple_in_integers(small.points));
    std::mt19937_64 rng(seed);
    const std::vector<Point> random = random_integer_points(rng, 40);
    CHECK(cocircular_quadruple_in_integers(random) == cocircular_quadruple_by_oracle(random));
  }

  const Input input = planted_cocircular(7);
  REQUIRE(input.points.size() == 200);
  REQUIRE(has_cocircular_quadruple(input));
  std::size_t accepted = 0;
  fuzz::ShrinkOptions options;
  options.progress = [&](const Input& now, std::size_t) {
    ++accepted;
    CHECK(has_cocircular_quadruple(now));  // every accepted step keeps the failure
  };
  const fuzz::ShrinkResult result = fuzz::shrink(input, has_cocircular_quadruple, options);
  INFO(result.tests << " tests");
  CHECK_FALSE(result.budget_out);
  CHECK(accepted > 0);
  REQUIRE(result.input.points.size() == 4);
  const auto& p = result.input.points;
  CHECK(oracle::orient2d(p[0], p[1], p[2]) != 0);
  CHECK(oracle::incircle(p[0], p[1], p[2], p[3]) == 0);
  CHECK(has_cocircular_quadruple(result.input));
}

TEST_CASE("coordinates are simplified only as far as the failure allows", "[fuzz][shrink]") {
  // Fails when one point has x == 0.1 exactly and another lies in [0.5, 3]^2.
  const auto in_box = [](const Point& p) {
    return p.x >= 0.5 && p.x <= 3 && p.y >= 0.5 && p.y <= 3;
  };
  const fuzz::StillFails predicate = [&](const Input& in) {
    const auto& p = in.points;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p[i].x == 0.1)
        for (std::size_t j = 0; j < p.size(); ++j)
          if (j != i && in_box(p[j])) return true;
    return false;
  };
  std::mt19937_64 rng(3);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * double(rng() >> 11) * 0x1p-53;
  };
  Input input;
  for (int i = 0; i < 198; ++i) input.points.push_back({uniform(-100, 100), uniform(-100, 100)});
  input.points.insert(input.points.begin() + 57, Point{0.1, uniform(-100, 100)});
  input.points.insert(input.points.begin() + 140, Point{uniform(0.5, 3), uniform(0.5, 3)});
  REQUIRE(predicate(input));

  const fuzz::ShrinkResult result = fuzz::shrink(input, predicate);
  CHECK_FALSE(result.budget_out);
  CHECK(predicate(result.input));
  REQUIRE(result.input.points.size() == 2);
  const auto& p = result.input.points;
  const Point& fixed = p[0].x == 0.1 ? p[0] : p[1];
  const Point& boxed = p[0].x == 0.1 ? p[1] : p[0];
  CHECK(fixed.x == 0.1);           // the coordinate the failure needs is kept
  CHECK(same_bits(fixed.y, 0.0));  // a free coordinate becomes +0
  CHECK(in_box(boxed));
  CHECK(boxed.x == std::round(boxed.x));  // box coordinates cannot be 0: small integers
  CHECK(boxed.y == std::round(boxed.y));

  fuzz::ShrinkOptions keep;
  keep.simplify_coordinates = false;
  const fuzz::ShrinkResult unsimplified = fuzz::shrink(input, predicate, keep);
  REQUIRE(unsimplified.input.points.size() == 2);
  CHECK(unsimplified.input.points[0] == input.points[57]);  // removal alone keeps the originals
  CHECK(unsimplified.input.points[1] == input.points[140]);
}

TEST_CASE("Naive-kernel failures of the dt implementations shrink to 8 points or fewer",
          "[fuzz][shrink]") {
  struct Case {
    const char* impl;
    const char* family;
  };
  // Each pair's first failure is a wrong mesh, except bowyer-watson's on clusters, which throws.
  for (const Case& c :
       {Case{"flip", "kettner"}, Case{"flip", "rounded-circle"}, Case{"flip", "clusters"},
        Case{"bowyer-watson", "kettner"}, Case{"bowyer-watson", "clusters"}, Case{"dnc", "kettner"},
        Case{"sweep", "rounded-circle"}, Case{"lift", "kettner"}, Case{"lift", "tiny"}}) {
    const Implementation* impl = find_implementation(c.impl);
    REQUIRE(impl != nullptr);
    const fuzz::Family* family = fuzz::find_family(c.family);
    REQUIRE(family != nullptr);
    // The first failing (size, seed) of the family.
    Input input;
    std::optional<Failure> original;
    for (std::size_t n : {100, 300, 1000, 2000}) {
      for (uint64_t seed : {1, 2, 3}) {
        input = family->generate(n, seed);
        if ((original = run_naive(*impl, input))) break;
      }
      if (original) break;
    }
    INFO(c.impl << " on " << c.family);
    REQUIRE(original);
    const auto start = std::chrono::steady_clock::now();
    const fuzz::StillFails predicate = same_failure(*impl, *original);
    const fuzz::ShrinkResult result = fuzz::shrink(input, predicate);
    const std::chrono::duration<double, std::milli> elapsed =
        std::chrono::steady_clock::now() - start;
    INFO((original->threw ? std::string("threw") : original->properties.front())
         << ": " << input.points.size() << " -> " << result.input.points.size() << " points, "
         << result.tests << " tests, " << elapsed.count() << " ms");
    CHECK(result.input.points.size() <= 8);
    CHECK(predicate(result.input));
    CHECK(run_naive(*impl, result.input).has_value());  // fails with the Naive kernel ...
    Mesh robust = impl->triangulate(result.input, {});  // ... and passes with the Robust one
    CHECK(properties::check(result.input, robust, {}).ok());
  }
}

TEST_CASE("segments and holes are renumbered, dropped and shrunk", "[fuzz][shrink]") {
  Input input;
  for (int i = 0; i < 12; ++i) input.points.push_back({double(i), double(i * i % 7)});
  input.segments = {{0, 1}, {2, 7}, {7, 9}, {3, 11}, {9, 10}, {5, 6}, {7, 2}};
  input.holes = {{0.5, 0.5}, {4.5, 1}, {9, 9}};
  const Point p2 = input.points[2], p7 = input.points[7], p9 = input.points[9];
  bool index_out_of_range = false;
  // Fails when segments p2-p7 and p7-p9 are present and the hole (4.5, 1) is there.
  const fuzz::StillFails predicate = [&](const Input& in) {
    const auto has = [&](const Point& a, const Point& b) {
      bool found = false;
      for (const Segment& s : in.segments) {
        if (s[0] >= in.points.size() || s[1] >= in.points.size())
          index_out_of_range = true;
        else
          found = found || (in.points[s[0]] == a && in.points[s[1]] == b);
      }
      return found;
    };
    const bool hole = std::find(in.holes.begin(), in.holes.end(), Point{4.5, 1}) != in.holes.end();
    return hole && has(p2, p7) && has(p7, p9);
  };
  fuzz::ShrinkOptions options;
  options.simplify_coordinates = false;
  const fuzz::ShrinkResult result = fuzz::shrink(input, predicate, options);
  CHECK_FALSE(index_out_of_range);
  CHECK(predicate(result.input));
  CHECK(result.input.points == std::vector<Point>{p2, p7, p9});
  CHECK(result.input.segments == std::vector<Segment>{{0, 1}, {1, 2}});
  CHECK(result.input.holes == std::vector<Point>{{4.5, 1}});

  // With coordinate simplification on, the coordinates the predicate pins cannot move.
  const fuzz::ShrinkResult simplified = fuzz::shrink(input, predicate);
  CHECK_FALSE(index_out_of_range);
  CHECK(predicate(simplified.input));
  CHECK(simplified.input.points.size() == 3);
  CHECK(simplified.input.segments.size() == 2);
}

TEST_CASE("the shrinker respects its budget, its precondition and determinism", "[fuzz][shrink]") {
  const Input input = planted_cocircular(11);

  fuzz::ShrinkOptions tiny;
  tiny.max_tests = 5;
  const fuzz::ShrinkResult cut = fuzz::shrink(input, has_cocircular_quadruple, tiny);
  CHECK(cut.budget_out);
  CHECK(cut.tests == 5);
  CHECK(has_cocircular_quadruple(cut.input));

  fuzz::ShrinkOptions no_time;
  no_time.max_seconds = 0;
  const fuzz::ShrinkResult at_once = fuzz::shrink(input, has_cocircular_quadruple, no_time);
  CHECK(at_once.budget_out);
  CHECK(at_once.tests == 1);  // only the check that the input fails at all
  CHECK(same_input(at_once.input, input));

  const auto never = [](const Input&) { return false; };
  CHECK_THROWS_AS(fuzz::shrink(input, never), std::invalid_argument);

  // Same input, same result; and no candidate is handed to the predicate twice (rounds of the
  // fixed-point loop revisit many, which the shrinker must remember).
  std::vector<Input> asked;
  const fuzz::StillFails recording = [&](const Input& in) {
    asked.push_back(in);
    return has_cocircular_quadruple(in);
  };
  const fuzz::ShrinkResult first = fuzz::shrink(input, recording);
  CHECK(first.tests == asked.size());
  std::size_t repeated = 0;
  for (std::size_t i = 0; i < asked.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (same_input(asked[i], asked[j])) ++repeated;
  CHECK(repeated == 0);
  const fuzz::ShrinkResult second = fuzz::shrink(input, recording);
  CHECK(same_input(first.input, second.input));
  CHECK(first.tests == second.tests);
}

TEST_CASE("catch2_snippet writes doubles that read back bit for bit", "[fuzz][shrink]") {
  Input input;
  input.points = {{-0.0, 0.0},
                  {5e-324, -5e-324},
                  {1.7976931348623157e308, -1.7976931348623157e308},
                  {0.1, 1.0 / 3},
                  {123456789012345680000.0, 2.2250738585072014e-308},
                  {1, -2}};
  input.segments = {{0, 5}, {3, 4}};
  input.holes = {{0.25, -0.0}};
  const std::string snippet = fuzz::catch2_snippet(
      input, "flip", "dt", "delaunay: edge (1, 3) \"is\" not \\ locally Delaunay");

  CHECK(snippet.find("#include \"registry/registry.h\"") != std::string::npos);
  CHECK(snippet.find("#include \"properties/check.h\"") != std::string::npos);
  CHECK(snippet.find(
            "TEST_CASE(\"flip: delaunay: edge (1, 3) \\\"is\\\" not \\\\ locally Delaunay\", "
            "\"[regression]\")") != std::string::npos);
  CHECK(snippet.find("circumspect::find_implementation(\"flip\")->triangulate(input, {})") !=
        std::string::npos);
  CHECK(snippet.find("Expectation::dt;") != std::string::npos);
  CHECK(snippet.find("REQUIRE(circumspect::properties::check(input, mesh, expect).ok());") !=
        std::string::npos);
  CHECK(snippet.find("{0, 5},\n      {3, 4},") != std::string::npos);

  // Every "{x, y}," line of a point block, parsed back with strtod, in order.
  const auto read_block = [&](const std::string& header) {
    std::vector<Point> points;
    std::size_t at = snippet.find(header);
    REQUIRE(at != std::string::npos);
    at = snippet.find('\n', at) + 1;
    for (std::size_t end; (end = snippet.find('\n', at)) != std::string::npos; at = end + 1) {
      const std::string line = snippet.substr(at, end - at);
      if (line.find("};") != std::string::npos) break;
      const char* text = line.c_str() + line.find('{') + 1;
      char* rest = nullptr;
      const double x = std::strtod(text, &rest);
      REQUIRE(*rest == ',');
      const double y = std::strtod(rest + 1, &rest);
      REQUIRE(*rest == '}');
      points.push_back({x, y});
    }
    return points;
  };
  const auto bits_equal = [](const std::vector<Point>& a, const std::vector<Point>& b) {
    Input u, v;
    u.points = a;
    v.points = b;
    return same_input(u, v);
  };
  CHECK(bits_equal(read_block("input.points = {"), input.points));
  CHECK(bits_equal(read_block("input.holes = {"), input.holes));
  // Integers and -0 are written as floating literals: "-0" would be the int 0, losing the sign.
  CHECK(snippet.find("{-0.0, 0.0},") != std::string::npos);
  CHECK(snippet.find("{1.0, -2.0},") != std::string::npos);

  CHECK_THROWS_AS(fuzz::catch2_snippet(input, "flip", "no-such-expectation", "x"),
                  std::invalid_argument);
  const std::string cdt = fuzz::catch2_snippet(Input{}, "cgal-cdt", "cdt", "a\nb");
  CHECK(cdt.find("Expectation::cdt;") != std::string::npos);
  CHECK(cdt.find("cgal-cdt: a\\012b") != std::string::npos);
  CHECK(cdt.find("input.points") == std::string::npos);
}
