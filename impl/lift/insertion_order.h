#pragma once
// The insertion order of `lift` (impl/lift/lift.cpp): a biased randomized insertion order (BRIO,
// Amenta, Choi and Rote 2003) whose rounds are sorted along a Hilbert curve of quantised
// coordinates. The order decides only how fast the hull is built, never what it is: every
// geometric decision is a kernel sign, and doubles are used here for nothing else.
//
// Deterministic: the random draws come from splitmix64 with a fixed seed (std::shuffle and the
// standard distributions are unspecified), the quantisation is plain IEEE arithmetic, and the
// sort is a stable radix sort, so the same points give the same order on every run.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace circumspect::impl::lift_detail {

// splitmix64 (Steele, Lea and Flood): a tiny seeded generator, the same on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  uint64_t state_;
};

// Position of cell (x, y) of a 2^bits × 2^bits grid along the Hilbert curve, two bits per level.
// Below each level the curve is the parent's turned by a swap of the axes and/or a reflection
// of both: those commute and are involutions, so the turn so far is two bits, updated by xor
// (the rule of the usual xy2d: swap when the quadrant's y bit is 0, and reflect too when its x
// bit is 1). Branch-free, since the bits of random points are unpredictable.
inline uint32_t hilbert_index(uint32_t x, uint32_t y, int bits) {
  uint32_t d = 0, swap = 0, flip = 0;
  for (int level = bits - 1; level >= 0; --level) {
    const uint32_t bx = (x >> level) & 1, by = (y >> level) & 1;
    const uint32_t exchange = swap & (bx ^ by);
    const uint32_t rx = bx ^ exchange ^ flip, ry = by ^ exchange ^ flip;
    d = d << 2 | ((3 * rx) ^ ry);
    const uint32_t turn = ry ^ 1;
    swap ^= turn;
    flip ^= turn & rx;
  }
  return d;
}

// Maps [lo, hi] to the cells 0 .. 2^13 - 1. Coordinates are only quantised for the order, so
// rounding is harmless; ranges too wide for a double (1e308 apart) are quartered first, and
// whatever is not a number in [0, 1] after scaling (a zero range, say) lands in cell 0.
class Quantiser {
 public:
  static constexpr double kTop = 8191.0;
  Quantiser(double lo, double hi) : lo_(lo) {
    double range = hi - lo;
    if (!std::isfinite(range)) {
      quarter_ = true;
      range = hi * 0.25 - lo * 0.25;
    }
    scale_ = range > 0 ? kTop / range : 0.0;
  }
  uint32_t operator()(double v) const {
    const double t = (quarter_ ? v * 0.25 - lo_ * 0.25 : v - lo_) * scale_;
    if (!(t > 0)) return 0;
    if (t >= kTop) return static_cast<uint32_t>(kTop);
    return static_cast<uint32_t>(t);
  }

 private:
  double lo_;
  double scale_ = 0;
  bool quarter_ = false;
};

// Input indices in insertion order: a BRIO. Each point draws its round on its own (round R with
// probability 1/2, R - 1 with 1/4, ..., round 0 takes the rest, about kFirstRound points), so
// the order needs no shuffle; rounds are sorted along a Hilbert curve, round 0 by random keys.
// One stable radix sort of (round, curve position) does it all, in one sequential pass over the
// input to make the keys: the points are read in input order, never gathered at random.
inline std::vector<uint32_t> brio_order(const std::vector<Point>& pts) {
  constexpr std::size_t kFirstRound = 64;
  const auto n = static_cast<uint32_t>(pts.size());
  std::vector<uint32_t> order(n);
  if (n == 0) return order;
  uint32_t rounds = 0;  // R
  while ((std::size_t{n} >> rounds) > kFirstRound) ++rounds;

  double xlo = pts[0].x, xhi = xlo, ylo = pts[0].y, yhi = ylo;
  for (const Point& p : pts) {
    xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x);
    ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
  }
  const Quantiser qx(xlo, xhi), qy(ylo, yhi);
  // key (31 bits: round << 26 | position) << 32 | input index.
  std::vector<uint64_t> keyed(n), other(n);
  SplitMix64 rng(0x6c69667420686c6cULL);  // fixed seed: the same input gives the same mesh
  for (uint32_t i = 0; i < n; ++i) {
    const uint64_t draw = rng.next();
    const auto depth = std::min(static_cast<uint32_t>(std::countl_zero(draw)), rounds);
    const uint32_t round = rounds - depth;
    const uint32_t position = round == 0 ? static_cast<uint32_t>(draw) & ((1u << 26) - 1)
                                         : hilbert_index(qx(pts[i].x), qy(pts[i].y), 13);
    keyed[i] = uint64_t{round << 26 | position} << 32 | i;
  }
  // LSD radix sort on the 31 key bits, 11 bits a pass; stable, so ties keep input order.
  for (int shift = 32; shift < 63; shift += 11) {
    std::vector<uint32_t> count(2049, 0);
    for (uint64_t k : keyed) ++count[((k >> shift) & 2047) + 1];
    for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
    for (uint64_t k : keyed) other[count[(k >> shift) & 2047]++] = k;
    keyed.swap(other);
  }
  for (uint32_t i = 0; i < n; ++i) order[i] = static_cast<uint32_t>(keyed[i]);
  return order;
}

}  // namespace circumspect::impl::lift_detail
