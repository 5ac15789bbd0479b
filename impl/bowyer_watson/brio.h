#pragma once
// The insertion order of bowyer-watson: a biased randomized insertion order (BRIO, Amenta, Choi
// and Rote 2003) whose rounds are each sorted along a Hilbert curve.
//
// The order decides only how long the point-location walks are, never the triangulation's
// correctness: every geometric decision is made later by the kernel, and nothing here does
// arithmetic whose rounding could matter (coordinates are compared through their bit patterns).
//
// Round: a point's round comes from a hash of its input index, geometrically distributed
// (round sizes about n·3/4, n·3/16, ...), as in CGAL's spatial_sort, so the expected cost of the
// randomized incremental construction holds while each round is spatially coherent.
//
// Curve: each coordinate is mapped monotonically to an integer — its bit pattern, signed, with
// the empty range of magnitudes below the smallest nonzero one squeezed out — then quantised to
// kCurveBits bits over the occupied range. In that warped space every binade gets the same share
// of the curve, so inputs that mix magnitudes (1e-300 with 1e300) or sit far from the origin
// stay ordered instead of collapsing into one cell; within one binade the map is linear.
//
// Key = round, then Hilbert index, then input index: one radix sort of 64-bit words. A cell
// that still holds many points (a grid a few ulps wide next to far points: the quantisation is
// too coarse for it) is then ordered by recursive median splits, the Hilbert order that CGAL's
// Hilbert_sort_median_2 computes, which adapts to any distribution; on ordinary input no cell
// is that crowded and this costs one scan. All of it is a pure function of the input
// (deterministic on every platform: std::nth_element's result depends only on its input
// sequence and the comparison).

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/types.h"

namespace circumspect::impl::bowyer_watson_detail {

// One 64-bit word per point: round (kRoundBits, up to 16 rounds), Hilbert index (kCurveBits per
// axis), input index (kIndexBits: inputs below 2^28 points).
inline constexpr int kCurveBits = 16;
inline constexpr int kIndexBits = 28;
inline constexpr int kRoundBits = 64 - kIndexBits - 2 * kCurveBits;
inline constexpr uint64_t kIndexMask = (uint64_t{1} << kIndexBits) - 1;

inline uint64_t splitmix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The Hilbert curve as a 4-state automaton (state = swap bit s, complement bit c: the transform
// of the current sub-square relative to the whole). Reading one bit of x and one of y, from the
// top, gives a base-4 digit and the next state. One level:
//   rx, ry = (x bit, y bit) complemented if c, swapped if s;
//   digit = (3·rx) xor ry        (the order (0,0), (0,1), (1,1), (1,0) of the four quadrants);
//   if ry = 0: s ^= 1, c ^= rx   (lower left: transposed; lower right: reflected on the other
//                                 diagonal; the upper two keep the parent's orientation).
// kHilbert2 applies two levels at once: index = state·16 + (2 x bits)·4 + (2 y bits), entry =
// digit pair << 2 | next state.
struct HilbertTable {
  std::array<uint8_t, 64> entry{};
  constexpr HilbertTable() {
    auto level = [](unsigned state, unsigned bx, unsigned by, unsigned& digit) {
      unsigned s = state >> 1, c = state & 1;
      unsigned rx = bx ^ c, ry = by ^ c;
      if (s) {
        const unsigned t = rx;
        rx = ry;
        ry = t;
      }
      digit = (3 * rx) ^ ry;
      if (ry == 0) {
        s ^= 1;
        c ^= rx;
      }
      return s << 1 | c;
    };
    for (unsigned state = 0; state < 4; ++state)
      for (unsigned x2 = 0; x2 < 4; ++x2)
        for (unsigned y2 = 0; y2 < 4; ++y2) {
          unsigned d1 = 0, d2 = 0;
          const unsigned mid = level(state, x2 >> 1, y2 >> 1, d1);
          const unsigned next = level(mid, x2 & 1, y2 & 1, d2);
          entry[state * 16 + x2 * 4 + y2] = static_cast<uint8_t>((d1 << 2 | d2) << 2 | next);
        }
  }
};
inline constexpr HilbertTable kHilbert2{};

// Position of the cell (x, y) of the 2^kCurveBits square grid along the Hilbert curve; cells
// consecutive on the curve share a side.
inline uint32_t hilbert_index(uint32_t x, uint32_t y) {
  uint32_t state = 0, d = 0;
  for (int shift = kCurveBits - 2; shift >= 0; shift -= 2) {
    const uint32_t e = kHilbert2.entry[state * 16 + ((x >> shift) & 3) * 4 + ((y >> shift) & 3)];
    d = d << 4 | e >> 2;
    state = e & 3;
  }
  return d;
}

// The monotone map of one axis: w(v) = sign(v)·(|v|'s bit pattern − that of the smallest nonzero
// magnitude on the axis + 1), 0 for ±0, so no range of magnitudes that no point has takes up
// curve. Monotone because a finite double's magnitude orders as its bit pattern.
class AxisWarp {
 public:
  template <class Get>
  AxisWarp(std::span<const Point> pts, Get get) {
    uint64_t smallest = kMagnitude;
    for (const Point& p : pts) {
      const uint64_t m = magnitude(get(p));
      if (m != 0 && m < smallest) smallest = m;
    }
    floor_ = smallest - 1;  // smallest nonzero magnitude maps to 1
    int64_t lo = INT64_MAX, hi = INT64_MIN;
    for (const Point& p : pts) {
      const int64_t w = warp(get(p));
      lo = w < lo ? w : lo;
      hi = w > hi ? w : hi;
    }
    lo_ = lo;
    const uint64_t span = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo);
    const int width = 64 - std::countl_zero(span);
    shift_ = width > kCurveBits ? width - kCurveBits : 0;
  }
  uint32_t operator()(double v) const {
    return static_cast<uint32_t>((static_cast<uint64_t>(warp(v)) - static_cast<uint64_t>(lo_)) >>
                                 shift_);
  }

 private:
  static constexpr uint64_t kMagnitude = ~uint64_t{0} >> 1;
  static uint64_t magnitude(double v) { return std::bit_cast<uint64_t>(v) & kMagnitude; }
  int64_t warp(double v) const {
    const uint64_t m = magnitude(v);
    if (m == 0) return 0;
    const int64_t w = static_cast<int64_t>(m - floor_);  // m >= smallest > floor_
    return std::bit_cast<uint64_t>(v) >> 63 ? -w : w;
  }
  uint64_t floor_ = 0;
  int64_t lo_ = 0;
  int shift_ = 0;
};

// A point with its input index, for sorting by value (no index chasing inside the sort).
struct Keyed {
  double x, y;
  uint32_t index;
};

// Hilbert order by recursive median splits. Axis `X` (0 = x, 1 = y) is split first; `UpX`,
// `UpY` say in which direction the curve runs along each axis in this cell. Ranges of at most
// kLeaf points keep their order.
class HilbertMedianSort {
 public:
  static constexpr std::ptrdiff_t kLeaf = 4;

  static void sort(std::span<Keyed> r) { recurse<0, false, false>(r.data(), r.data() + r.size()); }

 private:
  template <int Axis, bool Up>
  static bool less(const Keyed& a, const Keyed& b) {
    const double u = Axis == 0 ? a.x : a.y, v = Axis == 0 ? b.x : b.y;
    return Up ? v < u : u < v;
  }

  // Puts the median of [b, e) under less<Axis, Up> at the returned position, smaller before.
  template <int Axis, bool Up>
  static Keyed* split(Keyed* b, Keyed* e) {
    Keyed* m = b + (e - b) / 2;
    if (b < e) std::nth_element(b, m, e, less<Axis, Up>);
    return m;
  }

  // Every level halves the range by position (equal keys too), so the depth is at most about
  // log2(n) whatever the coordinates.
  template <int X, bool UpX, bool UpY>
  static void recurse(Keyed* b, Keyed* e) {
    constexpr int Y = 1 - X;
    if (e - b <= kLeaf) return;
    Keyed* m2 = split<X, UpX>(b, e);
    Keyed* m1 = split<Y, UpY>(b, m2);
    Keyed* m3 = split<Y, !UpY>(m2, e);
    recurse<Y, UpY, UpX>(b, m1);
    recurse<X, UpX, UpY>(m1, m2);
    recurse<X, UpX, UpY>(m2, m3);
    recurse<Y, !UpY, !UpX>(m3, e);
  }
};

// Runs of more than kCrowded words with the same round and cell, re-ordered by median splits.
inline constexpr std::size_t kCrowded = 32;
inline void order_crowded_cells(std::vector<uint64_t>& words, std::span<const Point> points) {
  std::vector<Keyed> run;
  for (std::size_t i = 0, j = 0; i < words.size(); i = j) {
    const uint64_t cell = words[i] >> kIndexBits;
    for (j = i + 1; j < words.size() && words[j] >> kIndexBits == cell;) ++j;
    if (j - i <= kCrowded) continue;
    run.clear();
    for (std::size_t k = i; k < j; ++k) {
      const auto index = static_cast<uint32_t>(words[k] & kIndexMask);
      run.push_back({points[index].x, points[index].y, index});
    }
    HilbertMedianSort::sort(run);
    for (std::size_t k = i; k < j; ++k) words[k] = cell << kIndexBits | run[k - i].index;
  }
}

// LSD radix sort of 64-bit words on their top `bits` bits (stable: equal tops keep their order).
inline void radix_sort_top(std::vector<uint64_t>& a, int bits) {
  constexpr int kDigit = 12;
  std::vector<uint64_t> b(a.size());
  std::vector<uint32_t> count(std::size_t{1} << kDigit);
  for (int low = 64 - bits; low < 64; low += kDigit) {
    const int width = 64 - low < kDigit ? 64 - low : kDigit;
    const uint64_t mask = (uint64_t{1} << width) - 1;
    std::fill(count.begin(), count.end(), 0u);
    for (uint64_t v : a) ++count[(v >> low) & mask];
    // A digit shared by every word leaves the order as it is.
    if (count[(a[0] >> low) & mask] == a.size()) continue;
    uint32_t sum = 0;
    for (uint32_t& c : count) sum += std::exchange(c, sum);
    for (uint64_t v : a) b[count[(v >> low) & mask]++] = v;
    a.swap(b);
  }
}

// The insertion order: one word per point, round by round, each round along the Hilbert curve;
// the low kIndexBits bits of word k are the input index of the k-th point to insert (the caller
// masks them out and keeps the words as its index table). Requires points.size() < 2^kIndexBits.
inline std::vector<uint64_t> brio_order(std::span<const Point> points, uint64_t seed) {
  const std::size_t n = points.size();
  std::vector<uint64_t> words(n);
  if (n == 0) return words;
  const AxisWarp wx(points, [](const Point& p) { return p.x; });
  const AxisWarp wy(points, [](const Point& p) { return p.y; });
  // Rounds: a point is at depth k with probability about 4^-k (two leading zero bits of its
  // hash per level), capped so that the deepest round, inserted first, still has about 16
  // points in expectation.
  int deepest = 0;
  while (deepest + 1 < (1 << kRoundBits) && (n >> (2 * (deepest + 1))) >= 16) ++deepest;
  for (std::size_t i = 0; i < n; ++i) {
    const int depth = std::countl_zero(splitmix64(seed ^ i) | 1) / 2;
    const uint64_t round = static_cast<uint64_t>(deepest - (depth < deepest ? depth : deepest));
    const uint64_t curve = hilbert_index(wx(points[i].x), wy(points[i].y));
    words[i] = (round << (2 * kCurveBits) | curve) << kIndexBits | i;
  }
  radix_sort_top(words, kRoundBits + 2 * kCurveBits);
  order_crowded_cells(words, points);
  return words;
}

}  // namespace circumspect::impl::bowyer_watson_detail
