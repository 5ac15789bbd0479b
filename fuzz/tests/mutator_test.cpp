// The mutator must be what it claims: its encoding decodes back bit for bit, and each
// PointMutation makes the exact relation its name promises (checked with the exact oracle),
// stays finite, within max_points and deterministic; mutate_bytes stays within max_size.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fuzz/decode.h"
#include "fuzz/generators.h"
#include "fuzz/mutator.h"
#include "oracle/exact.h"

using namespace circumspect;
using fuzz::PointMutation;

namespace {

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}
bool same_bits(const Point& a, const Point& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y);
}
bool same_bits(const std::vector<Point>& a, const std::vector<Point>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

bool finite(const std::vector<Point>& points) {
  return std::all_of(points.begin(), points.end(),
                     [](const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); });
}

std::vector<Point> family(const char* name, std::size_t n, uint64_t seed = 5) {
  const fuzz::Family* f = fuzz::find_family(name);
  REQUIRE(f != nullptr);
  return f->generate(n, seed).points;
}

std::vector<Point> round_trip(const std::vector<Point>& points) {
  std::vector<uint8_t> bytes = fuzz::encode_points(points);
  return fuzz::decode_points(bytes.data(), bytes.size(), points.size());
}

// Exactly m = (a + b) / 2, decided by the oracle: (a, 0), (m, 1), (b, 2) are collinear iff
// 2m − a − b = 0, with no rounding anywhere.
bool exact_midpoint(double a, double m, double b) {
  return oracle::orient2d({a, 0}, {m, 1}, {b, 2}) == 0;
}

// Ordered integer of a double, with both zeros at 0: neighbouring doubles differ by one.
int64_t ordinal(double v) {
  auto bits = std::bit_cast<int64_t>(v);
  return bits >= 0 ? bits : -(bits & std::numeric_limits<int64_t>::max());
}

// Inputs every operation is run on: sizes 0 to 64, signed zeros, subnormals, extreme values.
std::vector<std::vector<Point>> base_sets() {
  return {
      {},
      {{1, 2}},
      {{0.0, -0.0}, {-0.0, 0.0}},
      {{kTiny, -kTiny}, {-kTiny, 0.0}, {0x1p-1070, 0x1p-1060}},
      {{kMax, kMax}, {-kMax, kMax}, {kMax, -kMax}, {1e308, -1e308}},
      family("grid", 20),
      family("kettner", 30),
      family("rounded-circle", 40),
      family("mixed-magnitudes", 50),
      family("tiny", 16),
      family("huge", 64),
  };
}

// Small integer sets, on which every mirror image and midpoint is representable.
std::vector<std::vector<Point>> integer_sets() {
  return {family("grid", 25), family("grid-rotated", 30), family("lattice-circle", 40),
          family("rectangles", 24), family("convex", 12)};
}

constexpr PointMutation kAll[] = {
    PointMutation::rectangle_corner, PointMutation::reflect, PointMutation::copy_coordinate,
    PointMutation::duplicate,        PointMutation::scale,   PointMutation::translate,
    PointMutation::nudge,            PointMutation::midpoint, PointMutation::remove};

// Indices where a and b (of equal size) differ.
std::vector<std::size_t> changed(const std::vector<Point>& a, const std::vector<Point>& b) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) out.push_back(i);
  return out;
}

}  // namespace

TEST_CASE("encode_points decodes back bit for bit", "[fuzz][mutator]") {
  std::vector<std::vector<Point>> sets = base_sets();
  sets.push_back({{-0.0, -0.0}, {0.0, 0.0}, {-0.0, 1}, {kTiny, kTiny}, {-1e308, 1e-308}});
  for (const auto& f : fuzz::families()) sets.push_back(f.generate(64, 11).points);
  std::mt19937_64 rng(3);
  for (int n = 0; n < 20; ++n) {
    std::vector<Point> raw;
    while (raw.size() < std::size_t(n)) {
      double x = std::bit_cast<double>(rng()), y = std::bit_cast<double>(rng());
      if (std::isfinite(x) && std::isfinite(y)) raw.push_back({x, y});
    }
    sets.push_back(raw);
  }
  for (const auto& points : sets) {
    INFO(fuzz::describe_points(points));
    CHECK(same_bits(round_trip(points), points));
    std::vector<uint8_t> bytes = fuzz::encode_points(points);
    CHECK(same_bits(fuzz::decode_points(bytes.data(), bytes.size(), points.size() + 10), points));
    // A byte string is decoded as .node text only when it starts with '#'.
    CHECK((bytes.empty() || bytes[0] != '#'));
  }
  // A signed zero keeps its sign (Point's == would not notice).
  CHECK(std::signbit(round_trip({{-0.0, 0.0}})[0].x));
  CHECK_FALSE(std::signbit(round_trip({{-0.0, 0.0}})[0].y));
}

TEST_CASE("every mutation is finite, bounded and deterministic", "[fuzz][mutator]") {
  for (const auto& points : base_sets())
    for (PointMutation op : kAll)
      for (std::size_t max_points : {0, 1, 2, 3, 4, 5, 64})
        for (uint64_t seed = 0; seed < 12; ++seed) {
          auto a = fuzz::mutate_points(points, op, seed, max_points);
          auto b = fuzz::mutate_points(points, op, seed, max_points);
          INFO("op " << int(op) << " seed " << seed << " max " << max_points << " n "
                     << points.size());
          REQUIRE(finite(a));
          REQUIRE(a.size() <= max_points);
          REQUIRE(same_bits(a, b));
        }
  // Seeds matter: some two seeds give different results for every operation.
  for (PointMutation op : kAll) {
    std::vector<Point> points = family("kettner", 30);
    auto first = fuzz::mutate_points(points, op, 0, 64);
    bool differs = false;
    for (uint64_t seed = 1; seed < 20 && !differs; ++seed)
      differs = !same_bits(first, fuzz::mutate_points(points, op, seed, 64));
    CHECK(differs);
  }
}

TEST_CASE("rectangle_corner completes four exactly cocircular corners", "[fuzz][mutator]") {
  std::vector<std::vector<Point>> sets = integer_sets();
  for (const auto& extra : base_sets()) sets.push_back(extra);
  int proper = 0, total = 0;
  for (const auto& points : sets)
    for (uint64_t seed = 0; seed < 30; ++seed) {
      auto out = fuzz::mutate_points(points, PointMutation::rectangle_corner, seed, 64);
      if (points.size() >= 64) {
        CHECK(out.size() == 64);
        continue;
      }
      REQUIRE(out.size() >= std::max<std::size_t>(4, points.size() + 1));
      ++total;
      // The added corner d = (b.x, a.y) is last; a, b and c = (a.x, b.y) are in the set, and
      // they span a proper rectangle unless the set offered no pair to span one.
      const Point d = out.back();
      bool found = false;
      for (const Point& a : out)
        for (const Point& b : out) {
          Point c{a.x, b.y};
          if (found || a.x == b.x || a.y == b.y || !same_bits(b.x, d.x) || !same_bits(a.y, d.y) ||
              std::none_of(out.begin(), out.end(), [&](const Point& q) { return same_bits(q, c); }))
            continue;
          found = true;
          CHECK(oracle::orient2d(a, c, b) != 0);
          CHECK(oracle::incircle(a, c, b, d) == 0);
          CHECK(oracle::incircle(a, b, c, d) == 0);
        }
      proper += found;
    }
  // Degenerate rectangles happen only where the set offers no pair to span a proper one.
  CHECK(proper * 10 >= total * 8);
}

TEST_CASE("reflect adds an exact mirror image when it is representable", "[fuzz][mutator]") {
  // q's line x = q.x (or y = q.y) is exactly halfway between p and its image r.
  auto is_image = [](const std::vector<Point>& set, const Point& r) {
    for (const Point& p : set)
      for (const Point& q : set)
        if ((same_bits(r.y, p.y) && exact_midpoint(p.x, q.x, r.x) && p.x != q.x) ||
            (same_bits(r.x, p.x) && exact_midpoint(p.y, q.y, r.y) && p.y != q.y))
          return true;
    return false;
  };
  for (const auto& points : integer_sets())
    for (uint64_t seed = 0; seed < 30; ++seed) {
      auto out = fuzz::mutate_points(points, PointMutation::reflect, seed, 64);
      REQUIRE(out.size() == points.size() + 1);
      REQUIRE(same_bits(std::vector<Point>(out.begin(), out.end() - 1), points));
      INFO(fuzz::describe_points(out));
      CHECK(is_image(points, out.back()));
    }
  // Two points are enough: one is mirrored in the other's line.
  for (uint64_t seed = 0; seed < 10; ++seed) {
    auto out = fuzz::mutate_points({{1, 1}, {4, 7}}, PointMutation::reflect, seed, 64);
    REQUIRE(out.size() == 3);
    CHECK(is_image({out[0], out[1]}, out[2]));
  }
}

TEST_CASE("midpoint adds an exact, collinear midpoint when it is representable",
          "[fuzz][mutator]") {
  for (const auto& points : integer_sets())
    for (uint64_t seed = 0; seed < 30; ++seed) {
      auto out = fuzz::mutate_points(points, PointMutation::midpoint, seed, 64);
      REQUIRE(out.size() == points.size() + 1);
      const Point m = out.back();
      bool found = false;
      for (const Point& a : points)
        for (const Point& b : points)
          if (!same_bits(a, b) && exact_midpoint(a.x, m.x, b.x) && exact_midpoint(a.y, m.y, b.y)) {
            found = true;
            CHECK(oracle::orient2d(a, m, b) == 0);
          }
      INFO(fuzz::describe_points(out));
      CHECK(found);
    }
  // Near the top of the range the sum overflows; a representable midpoint is still found.
  const double below_max = std::nextafter(std::nextafter(kMax, 0.0), 0.0);
  for (uint64_t seed = 0; seed < 5; ++seed) {
    auto out = fuzz::mutate_points({{kMax, 0x1.8p1023}, {below_max, 0x1p1023}},
                                   PointMutation::midpoint, seed, 8);
    REQUIRE(out.size() == 3);
    CHECK(exact_midpoint(kMax, out[2].x, below_max));
    CHECK(exact_midpoint(0x1.8p1023, out[2].y, 0x1p1023));
  }
}

TEST_CASE("copy_coordinate puts two points on one axis-parallel line", "[fuzz][mutator]") {
  for (const auto& points : base_sets()) {
    if (points.size() < 2) continue;
    for (uint64_t seed = 0; seed < 30; ++seed) {
      auto out = fuzz::mutate_points(points, PointMutation::copy_coordinate, seed, 64);
      REQUIRE(out.size() == points.size());
      auto diff = changed(points, out);
      REQUIRE(diff.size() <= 1);
      if (diff.empty()) continue;  // the coordinate copied was equal already
      const Point p = points[diff[0]], q = out[diff[0]];
      bool kept_y = same_bits(p.y, q.y), kept_x = same_bits(p.x, q.x);
      CHECK(kept_x != kept_y);
      bool shares = false;
      for (std::size_t j = 0; j < out.size(); ++j)
        if (j != diff[0] && (kept_y ? same_bits(out[j].x, q.x) : same_bits(out[j].y, q.y)))
          shares = true;
      CHECK(shares);
    }
  }
}

TEST_CASE("duplicate adds a bitwise copy", "[fuzz][mutator]") {
  for (const auto& points : base_sets()) {
    for (uint64_t seed = 0; seed < 20; ++seed) {
      auto out = fuzz::mutate_points(points, PointMutation::duplicate, seed, 64);
      if (points.size() >= 64) {
        // At capacity the copy replaces another point: a bitwise pair exists.
        bool pair = false;
        for (std::size_t i = 0; i < out.size(); ++i)
          for (std::size_t j = i + 1; j < out.size(); ++j) pair = pair || same_bits(out[i], out[j]);
        CHECK(pair);
        continue;
      }
      // An empty set first gets a point to copy.
      REQUIRE(out.size() == std::max<std::size_t>(points.size(), 1) + 1);
      CHECK(std::any_of(out.begin(), out.end() - 1,
                        [&](const Point& p) { return same_bits(p, out.back()); }));
    }
  }
}

TEST_CASE("scale multiplies every coordinate by one power of two", "[fuzz][mutator]") {
  auto coordinates = [](const std::vector<Point>& points) {
    std::vector<double> out;
    for (const Point& p : points) out.insert(out.end(), {p.x, p.y});
    return out;
  };
  int exact = 0, runs = 0;
  for (const auto& points : base_sets()) {
    std::vector<double> in = coordinates(points);
    // The largest coordinate is the last to underflow and is never pushed past the range.
    auto largest = std::max_element(in.begin(), in.end(), [](double u, double v) {
      return std::fabs(u) < std::fabs(v);
    });
    if (largest == in.end() || *largest == 0) continue;
    for (uint64_t seed = 0; seed < 40; ++seed) {
      auto out_points = fuzz::mutate_points(points, PointMutation::scale, seed, 64);
      REQUIRE(out_points.size() == points.size());
      std::vector<double> out = coordinates(out_points);
      double to = out[std::size_t(largest - in.begin())];
      ++runs;
      if (to == 0) continue;  // scaled below the smallest subnormal: nothing to infer k from
      // ilogb of a rounded subnormal may be one off: one of three neighbouring k explains all.
      int k0 = std::ilogb(to) - std::ilogb(*largest);
      bool explained = false;
      for (int k = k0 - 1; k <= k0 + 1 && !explained; ++k) {
        explained = k != 0;
        for (std::size_t i = 0; i < in.size() && explained; ++i)
          explained = same_bits(out[i], std::ldexp(in[i], k));
      }
      CHECK(explained);
      // Where nothing was or became subnormal (or zero), the scaling is exact and every
      // orientation is unchanged.
      bool normal = true;
      for (std::size_t i = 0; i < in.size(); ++i)
        normal = normal && std::fpclassify(in[i]) != FP_SUBNORMAL &&
                 std::fpclassify(out[i]) != FP_SUBNORMAL && (in[i] == 0) == (out[i] == 0);
      if (!normal) continue;
      ++exact;
      for (std::size_t i = 0; i + 2 < points.size(); ++i)
        REQUIRE(oracle::orient2d(points[i], points[i + 1], points[i + 2]) ==
                oracle::orient2d(out_points[i], out_points[i + 1], out_points[i + 2]));
    }
  }
  CHECK(exact * 2 >= runs);  // most scalings are by small k, which are exact on these sets
}

TEST_CASE("translate adds one power of two to every x and/or every y", "[fuzz][mutator]") {
  // Whether the offset d (0 or ±2^k) explains axis `x` (or y) of every point: each coordinate
  // is the rounded sum, or unchanged where the sum would overflow.
  auto explained = [](const std::vector<Point>& in, const std::vector<Point>& out, bool x,
                      double d) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      double v = x ? in[i].x : in[i].y, w = x ? out[i].x : out[i].y;
      double sum = v + d;  // d = 0 leaves the axis as it is (-0.0 + 0 would be +0.0)
      if (!same_bits(w, d != 0 && std::isfinite(sum) ? sum : v)) return false;
    }
    return true;
  };
  auto some_offset = [&](const std::vector<Point>& in, const std::vector<Point>& out, bool x) {
    for (int k = -1074; k <= 1023; ++k)
      for (double s : {1.0, -1.0})
        if (explained(in, out, x, s * std::ldexp(1.0, k))) return true;
    return false;
  };
  int moved = 0;
  for (const auto& points : base_sets()) {
    if (points.empty()) continue;
    for (uint64_t seed = 0; seed < 12; ++seed) {
      auto out = fuzz::mutate_points(points, PointMutation::translate, seed, 64);
      REQUIRE(out.size() == points.size());
      bool x = some_offset(points, out, true), y = some_offset(points, out, false);
      bool x_fixed = explained(points, out, true, 0), y_fixed = explained(points, out, false, 0);
      INFO(fuzz::describe_points(points) << "->\n" << fuzz::describe_points(out));
      CHECK((x || x_fixed));
      CHECK((y || y_fixed));
      CHECK((x || y));
      moved += !same_bits(points, out);
    }
  }
  CHECK(moved > 0);
}

TEST_CASE("nudge moves one coordinate by a few units in the last place", "[fuzz][mutator]") {
  for (const auto& points : base_sets())
    for (uint64_t seed = 0; seed < 30; ++seed) {
      auto out = fuzz::mutate_points(points, PointMutation::nudge, seed, 64);
      if (points.empty()) continue;  // an empty set gets a fresh point first
      const std::vector<Point>& in = points;
      REQUIRE(out.size() == in.size());
      auto diff = changed(in, out);
      REQUIRE(diff.size() == 1);
      const Point p = in[diff[0]], q = out[diff[0]];
      int64_t dx = ordinal(q.x) - ordinal(p.x), dy = ordinal(q.y) - ordinal(p.y);
      CHECK(((dx == 0) != (dy == 0)));
      int64_t steps = std::abs(dx + dy);
      CHECK(steps >= 1);
      CHECK(steps <= 4);
    }
  // At the top of the range the nudge turns back rather than overflow.
  for (uint64_t seed = 0; seed < 20; ++seed) {
    auto out = fuzz::mutate_points({{kMax, -kMax}}, PointMutation::nudge, seed, 4);
    REQUIRE(out.size() == 1);
    CHECK(finite(out));
    CHECK(!same_bits(out[0], Point{kMax, -kMax}));
  }
}

TEST_CASE("remove deletes one point and keeps the order of the rest", "[fuzz][mutator]") {
  for (const auto& points : base_sets())
    for (uint64_t seed = 0; seed < 20; ++seed) {
      auto out = fuzz::mutate_points(points, PointMutation::remove, seed, 64);
      if (points.empty()) {
        CHECK(out.size() == 1);  // nothing to remove: a point is added instead
        continue;
      }
      REQUIRE(out.size() + 1 == points.size());
      std::size_t i = 0;
      while (i < out.size() && same_bits(out[i], points[i])) ++i;
      CHECK(same_bits(std::vector<Point>(out.begin() + std::ptrdiff_t(i), out.end()),
                      std::vector<Point>(points.begin() + std::ptrdiff_t(i) + 1, points.end())));
    }
}

TEST_CASE("operations that need more points than given add them", "[fuzz][mutator]") {
  for (PointMutation op : {PointMutation::rectangle_corner, PointMutation::reflect,
                           PointMutation::midpoint, PointMutation::copy_coordinate})
    for (uint64_t seed = 0; seed < 10; ++seed) {
      CHECK(fuzz::mutate_points({}, op, seed, 64).size() >= 2);
      CHECK(fuzz::mutate_points({{3, 4}}, op, seed, 64).size() >= 2);
    }
  // More points than max_points: the result is cut to max_points.
  auto cut = fuzz::mutate_points(family("grid", 30), PointMutation::copy_coordinate, 1, 10);
  CHECK(cut.size() == 10);
}

namespace {

// A stand-in for LLVMFuzzerMutate: fills the buffer to a size of its choice with '#'-free
// bytes, so the test can tell its output from an encoding.
std::size_t fill_mutate(uint8_t* data, std::size_t size, std::size_t max_size) {
  std::size_t n = std::min(max_size, size + 7);
  std::memset(data, 0xAB, n);
  return n;
}

}  // namespace

TEST_CASE("mutate_bytes stays within max_size and decodes to bounded finite points",
          "[fuzz][mutator]") {
  std::vector<uint8_t> seed_bytes = fuzz::encode_points(family("kettner", 40));
  std::string text = "# a .node seed\n3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
  for (std::size_t max_size : {0, 1, 3, 4, 19, 20, 21, 100, 700, 4096})
    for (unsigned seed = 0; seed < 40; ++seed)
      for (auto byte_mutate : {static_cast<decltype(&fill_mutate)>(nullptr), &fill_mutate}) {
        std::vector<uint8_t> buffer(std::max(max_size, seed_bytes.size()));
        std::size_t size = std::min(max_size, seed_bytes.size());
        std::copy_n(seed_bytes.begin(), size, buffer.begin());
        std::vector<uint8_t> again = buffer;
        std::size_t n = fuzz::mutate_bytes(buffer.data(), size, max_size, seed, 16, byte_mutate);
        std::size_t m = fuzz::mutate_bytes(again.data(), size, max_size, seed, 16, byte_mutate);
        INFO("max_size " << max_size << " seed " << seed);
        REQUIRE(n <= max_size);
        REQUIRE(n == m);
        REQUIRE(std::equal(buffer.begin(), buffer.begin() + std::ptrdiff_t(n), again.begin()));
        auto points = fuzz::decode_points(buffer.data(), n, 16);
        CHECK(points.size() <= 16);
        CHECK(finite(points));
      }
  // Text seeds are mutated structurally too, and then are bytes that decode to their points
  // with one mutation applied (so, at most one point more).
  int structural = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    std::vector<uint8_t> buffer(4096);
    std::copy(text.begin(), text.end(), buffer.begin());
    std::size_t n =
        fuzz::mutate_bytes(buffer.data(), text.size(), buffer.size(), seed, 64, &fill_mutate);
    bool by_bytes = n == text.size() + 7 && buffer[0] == 0xAB;
    if (by_bytes) continue;
    ++structural;
    auto points = fuzz::decode_points(buffer.data(), n, 64);
    CHECK(points.size() >= 2);
    CHECK(points.size() <= 4);
    CHECK(same_bits(points, round_trip(points)));
  }
  // Both kinds happen, about half each (40 seeds of a fair coin).
  CHECK(structural >= 8);
  CHECK(structural <= 32);
}
