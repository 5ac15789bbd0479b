#include "fuzz/pslg_mutator.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "fuzz/decode.h"
#include "fuzz/mutator.h"
#include "fuzz/random_stream.h"
#include "oracle/exact.h"

namespace circumspect::fuzz {
namespace {

using detail::Stream;

void put_u16(std::vector<uint8_t>& out, std::size_t v) {
  out.push_back(static_cast<uint8_t>(v));
  out.push_back(static_cast<uint8_t>(v >> 8));
}
void put_u64(std::vector<uint8_t>& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// Moves v by `steps` ulps; where that would leave the finite range, the other way.
double nudged(double v, int steps) {
  double w = v;
  for (int s = steps; s > 0; --s) w = std::nextafter(w, INFINITY);
  for (int s = steps; s < 0; ++s) w = std::nextafter(w, -INFINITY);
  return std::isfinite(w) ? w : nudged(v, -steps);
}

// (u + v) / 2 rounded once (exact whenever representable); the halves summed on overflow.
double midpoint_of(double u, double v) {
  double sum = u + v;
  return std::isfinite(sum) ? sum * 0.5 : u * 0.5 + v * 0.5;
}
Point midpoint(const Point& a, const Point& b) { return {midpoint_of(a.x, b.x), midpoint_of(a.y, b.y)}; }

// The mirror image of v through `about`, 2·about − v rounded once (so exact when representable);
// false when it is not finite.
bool mirrored(const Point& v, const Point& about, Point& out) {
  out = {2 * about.x - v.x, 2 * about.y - v.y};
  return std::isfinite(out.x) && std::isfinite(out.y);
}

bool finite(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

class Mutation {
 public:
  Mutation(Input input, uint64_t seed, std::size_t max_points, std::size_t max_segments)
      : in_(std::move(input)), draw_(seed), max_points_(max_points), max_segments_(max_segments) {
    clip();
  }

  Input apply(PslgMutation op) {
    switch (op) {
      case PslgMutation::point: point(); break;
      case PslgMutation::remove_point: remove_point(); break;
      case PslgMutation::add_segment: add_segment(); break;
      case PslgMutation::remove_segment: remove_segment(); break;
      case PslgMutation::through_point: through_point(); break;
      case PslgMutation::collinear_overlap: collinear_overlap(); break;
      case PslgMutation::crossing: crossing(); break;
      case PslgMutation::ulp_ending: ulp_ending(); break;
      case PslgMutation::move_hole: move_hole(); break;
      case PslgMutation::add_hole: add_hole(); break;
    }
    clip();
    return std::move(in_);
  }

 private:
  std::vector<Point>& points() { return in_.points; }
  std::size_t pick(std::size_t n) { return draw_.below(n); }

  // Every bound of the header holds afterwards, and every index is valid.
  void clip() {
    if (points().size() > max_points_) points().resize(max_points_);
    std::erase_if(in_.segments, [&](const Segment& s) {
      return s[0] >= points().size() || s[1] >= points().size();
    });
    if (in_.segments.size() > max_segments_) in_.segments.resize(max_segments_);
    if (in_.holes.size() > kMaxHoles) in_.holes.resize(kMaxHoles);
  }

  std::size_t room() const { return max_points_ - std::min(max_points_, in_.points.size()); }

  // A point on the scale of the set: small integers times a power of two near its magnitude.
  Point fresh_point() {
    double m = 0;
    for (const Point& p : in_.points) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
    int e = m == 0 ? 0 : std::ilogb(m) - 3;
    return {std::ldexp(double(draw_.between(-8, 8)), e), std::ldexp(double(draw_.between(-8, 8)), e)};
  }
  bool ensure_points(std::size_t count) {
    while (points().size() < count && points().size() < max_points_) points().push_back(fresh_point());
    return points().size() >= count;
  }
  uint32_t add_point(const Point& p) {
    points().push_back(p);
    return uint32_t(points().size() - 1);
  }
  // At max_segments a random segment makes way.
  void add(Segment s) {
    if (max_segments_ == 0) return;
    if (in_.segments.size() < max_segments_) in_.segments.push_back(s);
    else in_.segments[pick(in_.segments.size())] = s;
  }
  // A segment to build on: an existing one, or a new one between two points; false when the
  // input cannot have one.
  bool some_segment(Segment& s) {
    if (in_.segments.empty()) {
      if (!ensure_points(2) || max_segments_ == 0) return false;
      std::size_t i = pick(points().size()), j = (i + 1 + pick(points().size() - 1)) % points().size();
      add({uint32_t(i), uint32_t(j)});
    }
    s = in_.segments[pick(in_.segments.size())];
    return true;
  }

  void point() {
    static_assert(PointMutation::remove == PointMutation(kPointMutations - 1));
    auto op = static_cast<PointMutation>(draw_.below(kPointMutations - 1));  // not `remove`
    // The point mutations other than removal append or overwrite in place: indices keep their
    // meaning (and clip() would drop a segment past the end, should a set ever shrink).
    points() = mutate_points(points(), op, draw_.below(UINT64_MAX), max_points_);
  }

  void remove_point() {
    if (points().empty()) return add_segment();
    auto i = uint32_t(pick(points().size()));
    points().erase(points().begin() + i);
    std::erase_if(in_.segments, [&](const Segment& s) { return s[0] == i || s[1] == i; });
    for (Segment& s : in_.segments)
      for (uint32_t& v : s) v -= v > i;
  }

  void add_segment() {
    if (!ensure_points(2)) return;
    std::size_t i = pick(points().size()), j = (i + 1 + pick(points().size() - 1)) % points().size();
    add({uint32_t(i), uint32_t(j)});
  }

  void remove_segment() {
    if (in_.segments.empty()) return add_segment();
    in_.segments.erase(in_.segments.begin() + std::ptrdiff_t(pick(in_.segments.size())));
  }

  void through_point() {
    if (!ensure_points(2) || room() == 0) return add_segment();
    std::size_t q = pick(points().size()), p = (q + 1 + pick(points().size() - 1)) % points().size();
    Point r;
    if (!mirrored(points()[p], points()[q], r)) return add_segment();
    add({uint32_t(p), add_point(r)});
  }

  void collinear_overlap() {
    Segment s;
    if (!some_segment(s)) return;
    Point a = points()[s[0]], b = points()[s[1]], beyond;
    if (room() >= 2 && mirrored(a, b, beyond)) {
      uint32_t m = add_point(midpoint(a, b));
      add({m, add_point(beyond)});
    } else if (room() >= 1) {
      add({add_point(midpoint(a, b)), s[1]});
    } else {
      add({s[1], s[0]});  // the same segment again, reversed
    }
  }

  // The perpendicular of ab at its midpoint, half as long on either side (halving is exact).
  void crossing() {
    Segment s;
    if (!some_segment(s) || room() < 2) return add_segment();
    Point a = points()[s[0]], b = points()[s[1]], m = midpoint(a, b);
    Point half{midpoint_of(-b.y, a.y), midpoint_of(b.x, -a.x)};  // (−(b−a).y, (b−a).x) / 2
    Point c{m.x + half.x, m.y + half.y}, d{m.x - half.x, m.y - half.y};
    if (!finite(c) || !finite(d)) return add_segment();
    uint32_t i = add_point(c);
    add({i, add_point(d)});
  }

  // The midpoint of ab moved a few ulps in x or y, to either side, and joined to a point off ab.
  void ulp_ending() {
    Segment s;
    if (!some_segment(s) || room() < 2) return add_segment();
    Point a = points()[s[0]], b = points()[s[1]], e = midpoint(a, b);
    int steps = (draw_.coin() ? 1 : -1) * int(draw_.between(1, 3));
    double& moved = draw_.coin() ? e.x : e.y;
    moved = nudged(moved, steps);
    Point half{midpoint_of(-b.y, a.y), midpoint_of(b.x, -a.x)};
    int side = draw_.coin() ? 1 : -1;
    Point far{e.x + side * half.x, e.y + side * half.y};
    if (!finite(far)) return add_segment();
    uint32_t f = add_point(far);
    add({f, add_point(e)});
  }

  bool clear(const Point& seed) {
    for (const Point& p : in_.points)
      if (p == seed) return false;
    for (const Segment& s : in_.segments) {
      const Point &a = in_.points[s[0]], &b = in_.points[s[1]];
      if (std::min(a.x, b.x) <= seed.x && seed.x <= std::max(a.x, b.x) &&
          std::min(a.y, b.y) <= seed.y && seed.y <= std::max(a.y, b.y) &&
          oracle::orient2d(a, b, seed) == 0)
        return false;
    }
    return true;
  }

  // A seed from the points (a centroid of three, a midpoint of two), or the old one a few ulps
  // away; moved on by ulps until it is on no segment and no point.
  bool place_seed(Point& seed) {
    if (points().empty()) return false;
    const auto& p = points();
    switch (draw_.below(3)) {
      case 0: {
        const Point &a = p[pick(p.size())], &b = p[pick(p.size())], &c = p[pick(p.size())];
        seed = {a.x / 3 + b.x / 3 + c.x / 3, a.y / 3 + b.y / 3 + c.y / 3};
        break;
      }
      case 1: seed = midpoint(p[pick(p.size())], p[pick(p.size())]); break;
      default: seed.x = nudged(seed.x, int(draw_.between(1, 3)) * (draw_.coin() ? 1 : -1));
    }
    for (int tries = 0; tries < 8; ++tries) {
      if (clear(seed)) return true;
      seed.y = nudged(seed.y, 1);
    }
    return false;
  }

  void move_hole() {
    if (in_.holes.empty()) return add_hole();
    Point& seed = in_.holes[pick(in_.holes.size())];
    Point moved = seed;
    if (place_seed(moved)) seed = moved;
  }

  void add_hole() {
    if (!ensure_points(3)) return;
    Point seed = points()[pick(points().size())];
    if (!place_seed(seed)) return;
    if (in_.holes.size() < kMaxHoles) in_.holes.push_back(seed);
    else in_.holes[pick(in_.holes.size())] = seed;
  }

  Input in_;
  Stream draw_;
  std::size_t max_points_, max_segments_;
};

}  // namespace

std::vector<uint8_t> encode_pslg(const Input& input) {
  std::vector<uint8_t> points = encode_points(input.points);
  std::vector<uint8_t> out(kPslgHeaderBytes + points.size());
  out[0] = static_cast<uint8_t>(input.segments.size());
  out[1] = static_cast<uint8_t>(input.holes.size());
  out[2] = static_cast<uint8_t>(points.size());
  out[3] = static_cast<uint8_t>(points.size() >> 8);
  std::copy(points.begin(), points.end(), out.begin() + kPslgHeaderBytes);
  for (const Segment& s : input.segments) {
    put_u16(out, s[0]);
    put_u16(out, s[1]);
  }
  for (const Point& h : input.holes) {
    out.push_back(0);  // raw bits
    put_u64(out, std::bit_cast<uint64_t>(h.x));
    put_u64(out, std::bit_cast<uint64_t>(h.y));
  }
  return out;
}

Input mutate_pslg(const Input& input, PslgMutation op, uint64_t seed, std::size_t max_points,
                  std::size_t max_segments) {
  return Mutation(input, seed, max_points, max_segments).apply(op);
}

std::size_t mutate_pslg_bytes(uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed,
                              std::size_t max_points, std::size_t max_segments,
                              std::size_t (*byte_mutate)(uint8_t*, std::size_t, std::size_t)) {
  Stream draw(seed);
  if (byte_mutate && draw.coin()) return byte_mutate(data, size, max_size);
  auto op = static_cast<PslgMutation>(draw.below(kPslgMutations));
  Input input = mutate_pslg(decode_pslg(data, size, max_points, max_segments), op,
                            draw.below(UINT64_MAX), max_points, max_segments);
  std::vector<uint8_t> bytes = encode_pslg(input);
  if (bytes.size() > max_size && byte_mutate) return byte_mutate(data, size, max_size);
  // Without a byte mutator: holes, then segments, then points go until the encoding fits.
  // Below a header's size nothing fits, and such a buffer decodes to nothing anyway.
  while (bytes.size() > max_size && max_size >= kPslgHeaderBytes + 4) {
    if (!input.holes.empty()) input.holes.pop_back();
    else if (!input.segments.empty()) input.segments.pop_back();
    else input.points.pop_back();
    bytes = encode_pslg(input);
  }
  if (bytes.size() > max_size) return std::min(size, max_size);
  std::memcpy(data, bytes.data(), bytes.size());
  return bytes.size();
}

}  // namespace circumspect::fuzz
