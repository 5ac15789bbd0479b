// decode_pslg and the PSLG mutator: any bytes decode to a bounded, valid PSLG; encode_pslg
// decodes back bit for bit; each PslgMutation makes the constraint degeneracy its name promises
// (checked with the exact oracle), stays bounded and deterministic.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "fuzz/decode.h"
#include "fuzz/generators.h"
#include "fuzz/pslg_mutator.h"
#include "oracle/exact.h"

using namespace circumspect;
using fuzz::PslgMutation;

namespace {

constexpr std::size_t kPoints = 48, kSegments = 32;

bool same_bits(const std::vector<Point>& a, const std::vector<Point>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<uint64_t>(a[i].x) != std::bit_cast<uint64_t>(b[i].x) ||
        std::bit_cast<uint64_t>(a[i].y) != std::bit_cast<uint64_t>(b[i].y))
      return false;
  return true;
}
bool same(const Input& a, const Input& b) {
  return same_bits(a.points, b.points) && a.segments == b.segments && same_bits(a.holes, b.holes);
}

Input round_trip(const Input& in) {
  std::vector<uint8_t> bytes = fuzz::encode_pslg(in);
  return fuzz::decode_pslg(bytes.data(), bytes.size(), kPoints, kSegments);
}

// Every invariant decode_pslg and the mutations promise.
void require_bounded(const Input& in) {
  REQUIRE(in.points.size() <= kPoints);
  REQUIRE(in.segments.size() <= kSegments);
  REQUIRE(in.holes.size() <= fuzz::kMaxHoles);
  for (const Segment& s : in.segments) REQUIRE((s[0] < in.points.size() && s[1] < in.points.size()));
  for (const auto* list : {&in.points, &in.holes})
    for (const Point& p : *list) REQUIRE((std::isfinite(p.x) && std::isfinite(p.y)));
}

// PSLGs of every family, cut to the targets' bounds.
std::vector<Input> base_inputs() {
  std::vector<Input> out;
  for (const auto& f : fuzz::families()) {
    if (!f.pslg) continue;
    Input in = f.generate(40, 3);
    if (in.segments.size() > kSegments) in.segments.resize(kSegments);
    if (in.holes.size() > fuzz::kMaxHoles) in.holes.resize(fuzz::kMaxHoles);
    out.push_back(in);
  }
  out.push_back({});
  out.push_back({{{-0.0, 0.0}}, {}, {}});
  out.push_back({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}, {{1, 1}}});
  return out;
}

bool within_box(const Point& a, const Point& b, const Point& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// The segments of `after` (as coordinate pairs) that `before` does not have.
std::vector<std::pair<Point, Point>> new_segments(const Input& before, const Input& after) {
  auto key = [](const Input& in, const Segment& s) {
    const Point &a = in.points[s[0]], &b = in.points[s[1]];
    return std::array<double, 4>{a.x, a.y, b.x, b.y};
  };
  std::set<std::array<double, 4>> old;
  for (const Segment& s : before.segments) old.insert(key(before, s));
  std::vector<std::pair<Point, Point>> out;
  for (const Segment& s : after.segments)
    if (!old.count(key(after, s))) out.push_back({after.points[s[0]], after.points[s[1]]});
  return out;
}

// Integer PSLGs with room to grow: every midpoint and mirror image is exact.
Input integer_pslg(uint64_t seed) {
  std::mt19937_64 rng(seed);
  Input in;
  for (int i = 0; i < 10; ++i) in.points.push_back({double(rng() % 64) * 2, double(rng() % 64) * 2});
  for (uint32_t i = 0; i + 1 < 10; i += 2) in.segments.push_back({i, i + 1});
  return in;
}

}  // namespace

TEST_CASE("decode_pslg: any bytes give a bounded PSLG with valid indices", "[fuzz][decode]") {
  std::mt19937_64 rng(17);
  std::size_t with_segments = 0, with_holes = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<uint8_t> bytes(rng() % 400);
    for (auto& b : bytes) b = uint8_t(rng());
    Input in = fuzz::decode_pslg(bytes.data(), bytes.size(), kPoints, kSegments);
    require_bounded(in);
    with_segments += !in.segments.empty();
    with_holes += !in.holes.empty();
  }
  CHECK(with_segments > 1000);  // random bytes make PSLGs, not only point sets
  CHECK(with_holes > 1000);

  std::string poly = "# a square with a hole\n4 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n"
                     "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n1\n1 0x1p-1 2\n";
  Input in = fuzz::decode_pslg(reinterpret_cast<const uint8_t*>(poly.data()), poly.size(), kPoints, kSegments);
  REQUIRE(in.points.size() == 4);
  CHECK(in.segments == std::vector<Segment>{{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  REQUIRE(in.holes.size() == 1);
  CHECK(in.holes[0] == Point{0.5, 2});
  // Past max_points, points go and so do the segments that use them.
  Input cut = fuzz::decode_pslg(reinterpret_cast<const uint8_t*>(poly.data()), poly.size(), 3, kSegments);
  CHECK(cut.points.size() == 3);
  CHECK(cut.segments == std::vector<Segment>{{0, 1}, {1, 2}});
  std::string node = "# points only\n2 2 0 0\n1 0 0\n2 1 1\n";
  CHECK(fuzz::decode_pslg(reinterpret_cast<const uint8_t*>(node.data()), node.size(), kPoints, kSegments)
            .points.size() == 2);
  std::string broken = "# neither\nxyz\n";
  Input none = fuzz::decode_pslg(reinterpret_cast<const uint8_t*>(broken.data()), broken.size(), kPoints, kSegments);
  CHECK(none.points.empty());
  CHECK(none.segments.empty());
}

TEST_CASE("encode_pslg decodes back bit for bit", "[fuzz][mutator]") {
  for (const Input& in : base_inputs()) {
    INFO(fuzz::describe_points(in.points));
    CHECK(same(round_trip(in), in));
  }
  Input signs{{{-0.0, 0x1p-1074}, {1e308, -1e-308}}, {{1, 0}, {0, 0}}, {{-0.0, -0.0}}};
  Input back = round_trip(signs);
  CHECK(same(back, signs));
  CHECK(std::signbit(back.holes[0].x));
}

TEST_CASE("every PSLG mutation is bounded, valid and deterministic", "[fuzz][mutator]") {
  for (const Input& in : base_inputs())
    for (int op = 0; op < fuzz::kPslgMutations; ++op)
      for (uint64_t seed = 0; seed < 8; ++seed) {
        INFO("op " << op << " seed " << seed << " points " << in.points.size());
        Input a = fuzz::mutate_pslg(in, PslgMutation(op), seed, kPoints, kSegments);
        Input b = fuzz::mutate_pslg(in, PslgMutation(op), seed, kPoints, kSegments);
        require_bounded(a);
        REQUIRE(same(a, b));
        CHECK(same(round_trip(a), a));
      }
  // Each operation changes something, for some seed.
  Input start = integer_pslg(1);
  for (int op = 0; op < fuzz::kPslgMutations; ++op) {
    bool changed = false;
    for (uint64_t seed = 0; seed < 10 && !changed; ++seed)
      changed = !same(fuzz::mutate_pslg(start, PslgMutation(op), seed, kPoints, kSegments), start);
    INFO("op " << op);
    CHECK(changed);
  }
}

TEST_CASE("PSLG mutations make the relation their names promise", "[fuzz][mutator]") {
  for (uint64_t seed = 0; seed < 30; ++seed) {
    Input in = integer_pslg(seed);
    INFO("seed " << seed);
    // through_point: an existing point is exactly inside the new segment (its midpoint).
    Input through = fuzz::mutate_pslg(in, PslgMutation::through_point, seed, kPoints, kSegments);
    for (const auto& [a, b] : new_segments(in, through)) {
      bool on = false;
      for (const Point& p : in.points)
        on = on || (p != a && p != b && within_box(a, b, p) && oracle::orient2d(a, b, p) == 0);
      CHECK(on);
    }
    // collinear_overlap: the new segment is on the line of an old one and shares more than a point.
    Input overlap = fuzz::mutate_pslg(in, PslgMutation::collinear_overlap, seed, kPoints, kSegments);
    auto added = new_segments(in, overlap);
    REQUIRE(added.size() == 1);
    bool collinear = false;
    for (const Segment& s : in.segments) {
      const Point &a = in.points[s[0]], &b = in.points[s[1]];
      collinear = collinear || (oracle::orient2d(a, b, added[0].first) == 0 &&
                                oracle::orient2d(a, b, added[0].second) == 0 &&
                                within_box(a, b, added[0].first));
    }
    CHECK(collinear);
    // crossing: the new segment crosses an old one properly.
    Input crossing = fuzz::mutate_pslg(in, PslgMutation::crossing, seed, kPoints, kSegments);
    added = new_segments(in, crossing);
    REQUIRE(added.size() == 1);
    bool crosses = false;
    for (const Segment& s : in.segments) {
      const Point &a = in.points[s[0]], &b = in.points[s[1]], &c = added[0].first, &d = added[0].second;
      crosses = crosses || (oracle::orient2d(a, b, c) * oracle::orient2d(a, b, d) < 0 &&
                            oracle::orient2d(c, d, a) * oracle::orient2d(c, d, b) < 0);
    }
    CHECK(crosses);
    // ulp_ending: one end of the new segment is a few ulps from an old segment's midpoint, off it.
    Input ending = fuzz::mutate_pslg(in, PslgMutation::ulp_ending, seed, kPoints, kSegments);
    added = new_segments(in, ending);
    REQUIRE(added.size() == 1);
    bool near = false;
    for (const Segment& s : in.segments) {
      const Point &a = in.points[s[0]], &b = in.points[s[1]], &e = added[0].second;
      Point m{(a.x + b.x) / 2, (a.y + b.y) / 2};
      near = near || (std::fabs(e.x - m.x) + std::fabs(e.y - m.y) <= 4 * std::ldexp(1.0, std::ilogb(std::max({std::fabs(m.x), std::fabs(m.y), 1.0})) - 52) &&
                      e != m);
    }
    CHECK(near);
    // add_hole: a seed on no segment and no point.
    Input holed = fuzz::mutate_pslg(in, PslgMutation::add_hole, seed, kPoints, kSegments);
    for (const Point& h : holed.holes) {
      CHECK(std::find(holed.points.begin(), holed.points.end(), h) == holed.points.end());
      for (const Segment& s : holed.segments) {
        const Point &a = holed.points[s[0]], &b = holed.points[s[1]];
        CHECK_FALSE((within_box(a, b, h) && oracle::orient2d(a, b, h) == 0));
      }
    }
    // remove_point: the other segments keep their ends (by coordinates).
    Input removed = fuzz::mutate_pslg(in, PslgMutation::remove_point, seed, kPoints, kSegments);
    CHECK(removed.points.size() + 1 == in.points.size());
    CHECK(new_segments(in, removed).empty());
    CHECK(removed.segments.size() + 1 >= in.segments.size());
  }
}

TEST_CASE("mutate_pslg_bytes stays within max_size and decodes to a bounded PSLG", "[fuzz][mutator]") {
  std::vector<uint8_t> start = fuzz::encode_pslg(base_inputs()[2]);
  auto fill = [](uint8_t* data, std::size_t size, std::size_t max_size) -> std::size_t {
    std::size_t n = std::min(size + 7, max_size);
    std::fill(data, data + n, uint8_t{0xAB});
    return n;
  };
  std::size_t structural = 0;
  for (std::size_t max_size : {0, 3, 4, 8, 40, 300, 4096})
    for (unsigned seed = 0; seed < 40; ++seed)
      for (bool bytes_too : {false, true}) {
        std::vector<uint8_t> buffer(std::max(max_size, start.size()));
        std::size_t size = std::min(max_size, start.size());
        std::copy_n(start.begin(), size, buffer.begin());
        std::vector<uint8_t> again = buffer;
        auto byte_mutate = bytes_too ? +fill : nullptr;
        std::size_t n = fuzz::mutate_pslg_bytes(buffer.data(), size, max_size, seed, kPoints, kSegments, byte_mutate);
        std::size_t m = fuzz::mutate_pslg_bytes(again.data(), size, max_size, seed, kPoints, kSegments, byte_mutate);
        INFO("max_size " << max_size << " seed " << seed);
        REQUIRE(n <= max_size);
        REQUIRE(n == m);
        REQUIRE(std::equal(buffer.begin(), buffer.begin() + std::ptrdiff_t(n), again.begin()));
        require_bounded(fuzz::decode_pslg(buffer.data(), n, kPoints, kSegments));
        structural += bytes_too && max_size == 4096 && buffer[0] != 0xAB;
      }
  CHECK(structural >= 8);  // about half of 40 seeds decode, mutate and encode
  CHECK(structural <= 32);
}
