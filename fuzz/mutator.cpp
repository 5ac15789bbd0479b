#include "fuzz/mutator.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <random>
#include <utility>

#include "fuzz/decode.h"

namespace circumspect::fuzz {
namespace {

// The encoding is decode.cpp's raw family: header (family 0, k = 0, flags 0: one family for the
// whole set, no scaling, no translation), then each point as the bit patterns of x and y, little
// endian. Raw bits are the one family that can hold every finite double, -0.0 and subnormals
// included, and decode_one returns them untouched.
constexpr std::size_t kHeaderBytes = 4;
constexpr std::size_t kPointBytes = 16;

void put_u64(std::vector<uint8_t>& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

class Draw {
 public:
  explicit Draw(uint64_t seed) : rng_(seed) {}
  uint64_t next() { return rng_(); }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::size_t(rng_() % n); }
  int between(int lo, int hi) { return lo + int(below(std::size_t(hi - lo + 1))); }
  bool coin() { return rng_() & 1; }
  int sign() { return coin() ? 1 : -1; }

 private:
  std::mt19937_64 rng_;
};

double max_abs_coordinate(const std::vector<Point>& points) {
  double m = 0;
  for (const Point& p : points) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
  return m;
}

// Moves v by `steps` units in the last place; where that would leave the finite range it moves
// the other way instead, so the result is always finite and always differs from v.
double nudged(double v, int steps) {
  double w = v;
  for (int s = steps; s > 0; --s) w = std::nextafter(w, INFINITY);
  for (int s = steps; s < 0; ++s) w = std::nextafter(w, -INFINITY);
  return std::isfinite(w) ? w : nudged(v, -steps);
}

// The mirror image of v about `about`, 2·about − v, rounded once (so exact whenever the value
// is representable); when 2·about overflows, about + (about − v) instead.
double mirrored(double v, double about) {
  double twice = 2 * about;
  return std::isfinite(twice) ? twice - v : about + (about - v);
}

// (u + v) / 2 rounded once: halving is exact in the normal range, so halving the rounded sum
// is the correctly rounded midpoint; when the sum overflows, the halves are exact and summed.
double midpoint_of(double u, double v) {
  double sum = u + v;
  return std::isfinite(sum) ? sum * 0.5 : u * 0.5 + v * 0.5;
}

// One mutation in progress: the points, the random stream and the size bound.
class Mutation {
 public:
  Mutation(std::vector<Point> points, uint64_t seed, std::size_t max_points)
      : p_(std::move(points)), draw_(seed), max_(max_points) {
    if (p_.size() > max_) p_.resize(max_);
  }

  std::vector<Point> apply(PointMutation op) {
    switch (op) {
      case PointMutation::rectangle_corner: rectangle_corner(); break;
      case PointMutation::reflect: reflect(); break;
      case PointMutation::copy_coordinate: copy_coordinate(); break;
      case PointMutation::duplicate: duplicate(); break;
      case PointMutation::scale: scale(); break;
      case PointMutation::translate: translate(); break;
      case PointMutation::nudge: nudge(); break;
      case PointMutation::midpoint: midpoint(); break;
      case PointMutation::remove: remove(); break;
    }
    return std::move(p_);
  }

 private:
  static constexpr std::size_t kNone = std::size_t(-1);

  // A point on the scale of the set: small integers times 2^e, with e chosen so that the
  // integers reach about the largest coordinate (integers themselves for an all-zero set).
  // ldexp(±8, e) ≤ 2^(ilogb(max)+1) stays finite.
  Point fresh_point() {
    double m = max_abs_coordinate(p_);
    int e = m == 0 ? 0 : std::ilogb(m) - 3;
    double x = draw_.between(-8, 8), y = draw_.between(-8, 8);
    return {std::ldexp(x, e), std::ldexp(y, e)};
  }

  // Grows the set with fresh points until it has `count` (or max_points); whether it has them.
  bool ensure(std::size_t count) {
    while (p_.size() < count && p_.size() < max_) p_.push_back(fresh_point());
    return p_.size() >= count;
  }

  std::size_t pick() { return draw_.below(p_.size()); }
  std::size_t pick_other(std::size_t i) { return (i + 1 + draw_.below(p_.size() - 1)) % p_.size(); }

  // Appends q; at max_points it replaces a point that is none of `keep` (the operands whose
  // relation with q the mutation makes). Returns q's index, or kNone when there is no room.
  std::size_t add(Point q, std::initializer_list<std::size_t> keep) {
    if (p_.size() < max_) {
      p_.push_back(q);
      return p_.size() - 1;
    }
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (std::find(keep.begin(), keep.end(), i) == keep.end()) free.push_back(i);
    if (free.empty()) return kNone;
    std::size_t i = free[draw_.below(free.size())];
    p_[i] = q;
    return i;
  }

  // Two operand indices, preferring (a few tries) points that differ in both coordinates, so
  // that the rectangle, mirror or midpoint they span is not degenerate.
  std::pair<std::size_t, std::size_t> pick_pair() {
    std::size_t i = pick(), j = pick_other(i);
    for (int tries = 0; tries < 8 && (p_[i].x == p_[j].x || p_[i].y == p_[j].y); ++tries) {
      i = pick();
      j = pick_other(i);
    }
    return {i, j};
  }

  // Corners a, b, c = (a.x, b.y) and d = (b.x, a.y): an axis-aligned rectangle, whose four
  // corners are exactly cocircular (its sides are exact, its diagonals meet at the centre).
  // A third point of the set is moved onto c when there is one, so the rectangle is on three
  // points of the set and d is the one added.
  void rectangle_corner() {
    if (!ensure(2)) return;
    auto [a, b] = pick_pair();
    Point c{p_[a].x, p_[b].y}, d{p_[b].x, p_[a].y};
    std::size_t ci;
    if (p_.size() >= 3) {
      do ci = pick(); while (ci == a || ci == b);
      p_[ci] = c;
    } else {
      ci = add(c, {a, b});
    }
    add(d, {a, b, ci});
  }

  // Adds the mirror image of a point in the vertical (or horizontal) line through another:
  // pairs of mirror images make isosceles trapezoids, which are cocircular. When the image is
  // not finite, the foot of the point on the mirror line is added instead (still collinear).
  void reflect() {
    if (!ensure(2)) return;
    auto [i, j] = pick_pair();
    Point q = p_[i];
    bool vertical = draw_.coin();
    Point image = vertical ? Point{mirrored(q.x, p_[j].x), q.y}
                           : Point{q.x, mirrored(q.y, p_[j].y)};
    if (!std::isfinite(image.x) || !std::isfinite(image.y))
      image = vertical ? Point{p_[j].x, q.y} : Point{q.x, p_[j].y};
    add(image, {i, j});
  }

  // Two points on one vertical (or horizontal) line.
  void copy_coordinate() {
    if (!ensure(2)) return;
    std::size_t i = pick(), j = pick_other(i);
    if (draw_.coin())
      p_[i].x = p_[j].x;
    else
      p_[i].y = p_[j].y;
  }

  void duplicate() {
    if (!ensure(1)) return;
    std::size_t i = pick();
    add(p_[i], {i});
  }

  // 2^k with |k| mostly small (exact) and sometimes up to 1100 (into the subnormals, where
  // points merge); k is capped so that the largest coordinate stays finite.
  void scale() {
    if (!ensure(1)) return;
    int sign = draw_.sign();
    int k = sign * (draw_.below(4) ? draw_.between(1, 8) : draw_.between(9, 1100));
    double m = max_abs_coordinate(p_);
    if (m > 0) {
      int cap = 1023 - std::ilogb(m);  // ilogb(ldexp(m, cap)) = 1023: finite
      if (k > cap) k = cap;
      if (k == 0) k = -draw_.between(1, 8);
    }
    for (Point& q : p_) q = {std::ldexp(q.x, k), std::ldexp(q.y, k)};
  }

  // ±2^k on x, y or both, k near the set's scale (so the sum rounds, often onto a degeneracy)
  // or anywhere in the range. A coordinate whose sum would overflow keeps its value.
  void translate() {
    if (!ensure(1)) return;
    double m = max_abs_coordinate(p_);
    int scale = m == 0 ? 0 : std::ilogb(m);
    int k = draw_.below(4) ? scale + draw_.between(-60, 4) : draw_.between(-1074, 1023);
    k = std::clamp(k, -1074, 1023);
    std::size_t axes = 1 + draw_.below(3);  // bit 0: x, bit 1: y
    double dx = (axes & 1) ? draw_.sign() * std::ldexp(1.0, k) : 0.0;
    double dy = (axes & 2) ? draw_.sign() * std::ldexp(1.0, k) : 0.0;
    for (Point& q : p_) {
      double x = q.x + dx, y = q.y + dy;
      if (dx != 0 && std::isfinite(x)) q.x = x;
      if (dy != 0 && std::isfinite(y)) q.y = y;
    }
  }

  void nudge() {
    if (!ensure(1)) return;
    Point& q = p_[pick()];
    double& v = draw_.coin() ? q.x : q.y;
    int sign = draw_.sign();
    v = nudged(v, sign * draw_.between(1, 4));
  }

  void midpoint() {
    if (!ensure(2)) return;
    auto [i, j] = pick_pair();
    add({midpoint_of(p_[i].x, p_[j].x), midpoint_of(p_[i].y, p_[j].y)}, {i, j});
  }

  // Removing from an empty set adds a point instead: a mutation should change something.
  void remove() {
    if (p_.empty()) {
      ensure(1);
      return;
    }
    p_.erase(p_.begin() + std::ptrdiff_t(pick()));
  }

  std::vector<Point> p_;
  Draw draw_;
  std::size_t max_;
};

}  // namespace

std::vector<uint8_t> encode_points(const std::vector<Point>& points) {
  std::vector<uint8_t> out(kHeaderBytes, 0);
  out.reserve(kHeaderBytes + kPointBytes * points.size());
  for (const Point& p : points) {
    put_u64(out, std::bit_cast<uint64_t>(p.x));
    put_u64(out, std::bit_cast<uint64_t>(p.y));
  }
  return out;
}

std::vector<Point> mutate_points(const std::vector<Point>& points, PointMutation op, uint64_t seed,
                                 std::size_t max_points) {
  return Mutation(points, seed, max_points).apply(op);
}

std::size_t mutate_bytes(uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed,
                         std::size_t max_points,
                         std::size_t (*byte_mutate)(uint8_t*, std::size_t, std::size_t)) {
  Draw draw(seed);
  if (byte_mutate && draw.coin()) return byte_mutate(data, size, max_size);
  auto op = static_cast<PointMutation>(draw.below(kPointMutations));
  std::vector<Point> points = decode_points(data, size, max_points);
  std::vector<uint8_t> bytes = encode_points(mutate_points(points, op, draw.next(), max_points));
  if (bytes.size() > max_size) {
    if (byte_mutate) return byte_mutate(data, size, max_size);
    // Without a byte mutator: the first points that fit (an encoding's prefix of whole points
    // is the encoding of those points). Below a header's size no encoding fits, and such a
    // buffer decodes to no points anyway, so it is left as it is.
    if (max_size < kHeaderBytes) return std::min(size, max_size);
    bytes.resize(kHeaderBytes + (max_size - kHeaderBytes) / kPointBytes * kPointBytes);
  }
  std::memcpy(data, bytes.data(), bytes.size());
  return bytes.size();
}

}  // namespace circumspect::fuzz
