#include "fuzz/decode.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "core/io.h"

namespace circumspect::fuzz {

uint64_t ByteReader::u64() {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t{u8()} << (8 * i);
  return v;
}

namespace {

// Moves v by `steps` units in the last place (nextafter keeps it exact across binade edges).
double nudge(double v, int steps) {
  for (; steps > 0; --steps) v = std::nextafter(v, INFINITY);
  for (; steps < 0; ++steps) v = std::nextafter(v, -INFINITY);
  return v;
}

// Integer points of x² + y² = 65², in angular order (65 = 5·13 has many representations).
const std::vector<Point>& lattice_circle_65() {
  static const std::vector<Point> points = [] {
    std::vector<Point> out;
    constexpr int r = 65;
    for (int quadrant = 0; quadrant < 4; ++quadrant)
      for (int x = r; x > 0; --x)
        for (int y = 0; y < r; ++y)
          if (x * x + y * y == r * r) {
            // Rotate (x, y) by quadrant · 90°, exactly.
            Point p{double(x), double(y)};
            for (int q = 0; q < quadrant; ++q) p = {-p.y, p.x};
            out.push_back(p);
          }
    return out;
  }();
  return points;
}

Point decode_one(ByteReader& in, uint8_t family) {
  switch (family % 6) {
    case 0: {  // raw bit patterns; non-finite ones fold to zero
      double x = std::bit_cast<double>(in.u64()), y = std::bit_cast<double>(in.u64());
      return {std::isfinite(x) ? x : 0.0, std::isfinite(y) ? y : 0.0};
    }
    case 1: {  // Kettner et al.: ulp steps around points on the diagonal y = x
      static constexpr std::array<double, 4> base = {0.5, 12.0, 24.0, 17.300000000000001};
      double b = base[in.u8() % base.size()];
      return {nudge(b, in.i8()), nudge(b, in.i8())};
    }
    case 2:  // a small integer lattice: collinear and cocircular subsets abound
      return {double(in.i8() % 8), double(in.i8() % 8)};
    case 3: {  // exactly cocircular lattice points, some nudged by an ulp
      const auto& circle = lattice_circle_65();
      Point p = circle[in.u8() % circle.size()];
      int8_t n = in.i8();
      return (n % 4 == 0) ? Point{nudge(p.x, n / 4 % 3), nudge(p.y, n / 16)} : p;
    }
    case 4: {  // rounded points of the unit circle, nudged by a few ulps
      double angle = in.u16() * (2 * M_PI / 65536.0);
      return {nudge(std::cos(angle), in.i8() % 3), nudge(std::sin(angle), in.i8() % 3)};
    }
    default: {  // a line of dyadic slope 3/2^s through the origin, nudged
      double t = in.i16() * 0x1p-6;
      int s = in.u8() % 4;
      return {nudge(t, in.i8() % 2), nudge(t * 3 * std::ldexp(1.0, -s), in.i8() % 2)};
    }
  }
}

// Scaling by 2^k is exact unless it underflows or overflows; a point that would become
// infinite keeps its unscaled value, so the set stays finite.
void scale_and_translate(std::vector<Point>& points, int k, int shift_exponent, bool translate) {
  for (auto& p : points) {
    Point q{std::ldexp(p.x, k), std::ldexp(p.y, k)};
    if (std::isfinite(q.x) && std::isfinite(q.y)) p = q;
    if (translate) {
      double offset = std::ldexp(1.0, shift_exponent);
      Point t{p.x + offset, p.y + offset};
      if (std::isfinite(t.x) && std::isfinite(t.y)) p = t;
    }
  }
}

std::vector<Point> decode_text(const uint8_t* data, std::size_t size, std::size_t max_points) {
  try {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    Input input = parse_node_text(text, "fuzz-input.node");
    if (input.points.size() > max_points) input.points.resize(max_points);
    return input.points;
  } catch (const InputError&) {
    return {};
  }
}

Input decode_pslg_text(const uint8_t* data, std::size_t size, std::size_t max_points,
                       std::size_t max_segments) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  Input input;
  try {
    input = parse_poly_text(text, "fuzz-input.poly");
  } catch (const InputError&) {
    try {
      input = parse_node_text(text, "fuzz-input.node");
    } catch (const InputError&) {
      return {};
    }
  }
  if (input.points.size() > max_points) input.points.resize(max_points);
  std::erase_if(input.segments, [&](const Segment& s) {
    return s[0] >= input.points.size() || s[1] >= input.points.size();
  });
  if (input.segments.size() > max_segments) input.segments.resize(max_segments);
  if (input.holes.size() > kMaxHoles) input.holes.resize(kMaxHoles);
  return input;
}

// The seed of a hole of odd kind: the centroid of three points, each coordinate a third of each
// summand (so it stays finite for every finite input).
Point centroid(const Point& a, const Point& b, const Point& c) {
  return {a.x / 3 + b.x / 3 + c.x / 3, a.y / 3 + b.y / 3 + c.y / 3};
}

}  // namespace

Input decode_pslg(const uint8_t* data, std::size_t size, std::size_t max_points,
                  std::size_t max_segments) {
  if (size > 0 && data[0] == '#') return decode_pslg_text(data, size, max_points, max_segments);
  ByteReader header(data, size);
  std::size_t segments = std::min<std::size_t>(header.u8(), max_segments);
  std::size_t holes = header.u8() % (kMaxHoles + 1);
  std::size_t rest = size > kPslgHeaderBytes ? size - kPslgHeaderBytes : 0;
  std::size_t block = std::min<std::size_t>(header.u16(), rest);
  Input input;
  input.points = decode_points(data + kPslgHeaderBytes, block, max_points);
  ByteReader in(data + kPslgHeaderBytes + block, rest - block);
  const std::size_t n = input.points.size();
  for (std::size_t k = 0; k < segments && n > 0; ++k) {
    uint32_t a = in.u16() % n, b = in.u16() % n;
    input.segments.push_back({a, b});
  }
  for (std::size_t k = 0; k < holes; ++k) {
    if (in.u8() % 2 == 0) {
      double x = std::bit_cast<double>(in.u64()), y = std::bit_cast<double>(in.u64());
      input.holes.push_back({std::isfinite(x) ? x : 0.0, std::isfinite(y) ? y : 0.0});
    } else if (n > 0) {
      const auto& p = input.points;
      std::size_t a = in.u8() % n, b = in.u8() % n, c = in.u8() % n;  // read in this order
      input.holes.push_back(centroid(p[a], p[b], p[c]));
    } else {
      input.holes.push_back({0, 0});
    }
  }
  // No points, no domain: holes would mean nothing, and a .poly without vertices takes them
  // from a sibling .node, so its text could not carry them back.
  if (n == 0) input.holes.clear();
  return input;
}

std::vector<Point> decode_points(const uint8_t* data, std::size_t size, std::size_t max_points) {
  if (size > 0 && data[0] == '#') return decode_text(data, size, max_points);
  ByteReader in(data, size);
  uint8_t family = in.u8();
  int k = in.i16() % 1100;  // 2^k from about 2^-1100 (all subnormal or zero) to 2^1100
  uint8_t flags = in.u8();
  std::vector<Point> points;
  while (!in.exhausted() && points.size() < max_points) {
    // Bit 0 of the flags mixes families point by point; otherwise one family for the set.
    uint8_t f = (flags & 1) ? in.u8() : family;
    points.push_back(decode_one(in, f));
  }
  // Bit 2 scales the set by 2^k, bit 1 translates it by 2^(k/4) in x and y.
  if (flags & 6) scale_and_translate(points, (flags & 4) ? k : 0, k / 4, flags & 2);
  return points;
}

std::string describe_points(const std::vector<Point>& points) {
  std::string out;
  char line[128];
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::snprintf(line, sizeof line, "  %zu %a %a\n", i + 1, points[i].x, points[i].y);
    out += line;
  }
  return out;
}

void report_finding(const std::string& what, const std::vector<Point>& points) {
  std::fprintf(stderr, "FINDING: %s\n# as a .node file:\n%zu 2 0 0\n%s", what.c_str(),
               points.size(), describe_points(points).c_str());
  std::fflush(stderr);
  std::abort();
}

void report_pslg_finding(const std::string& what, const Input& input) {
  std::fprintf(stderr, "FINDING: %s\n# as a .poly file:\n%s", what.c_str(), poly_text(input).c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace circumspect::fuzz
