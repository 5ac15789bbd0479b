#pragma once
// Input families for the predicate tests: each is a list of queries (point triples for orient2d,
// quadruples for incircle) chosen to be easy, near-degenerate, exactly degenerate, or extreme in
// magnitude. Deterministic (fixed seeds), so a failure names a reproducible query.

#include <algorithm>
#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/types.h"
#include "fuzz/generators.h"

namespace circumspect::test {

using Triple = std::array<Point, 3>;
using Quad = std::array<Point, 4>;

struct Family {
  std::string name;
  std::vector<Triple> triples;
  std::vector<Quad> quads;
};

inline double ulp_step(double v, int k) {  // v moved by k units in the last place of 0.5
  return v + k * 0x1p-53;
}

// Kettner, Mehlhorn, Pion, Schirra, Yap, "Classroom examples of robustness problems in geometric
// computations" (2008): a 256x256 grid of the doubles next to p, against the line q r.
inline Family kettner_orient() {
  Family f{"kettner grids", {}, {}};
  const Triple configs[] = {
      {{{0.5, 0.5}, {12, 12}, {24, 24}}},
      {{{0.50000000000002531, 0.5000000000000171}, {17.300000000000001, 17.300000000000001},
        {24.00000000000005, 24.0000000000000053}}},
      {{{0.5, 0.5}, {8.8000000000000007, 7.7000000000000002}, {12.1, 12.1}}},
  };
  for (const auto& t : configs) {
    for (int i = 0; i < 256; ++i) {
      for (int j = 0; j < 256; ++j) {
        f.triples.push_back({Point{ulp_step(t[0].x, i), ulp_step(t[0].y, j)}, t[1], t[2]});
      }
    }
  }
  return f;
}

// The incircle analogue: grids of doubles next to points of the unit circle, against the circle
// through (1,0), (0,1), (-1,0), which is exactly the unit circle.
inline Family kettner_incircle() {
  Family f{"kettner incircle grids", {}, {}};
  const Point a{1, 0}, b{0, 1}, c{-1, 0};
  const Point centres[] = {{0.6, 0.8}, {std::sqrt(0.5), std::sqrt(0.5)}, {-0.28, -0.96}};
  for (const Point& p : centres) {
    for (int i = -32; i < 32; ++i) {
      for (int j = -32; j < 32; ++j) {
        f.quads.push_back({a, b, c, Point{ulp_step(p.x, i), ulp_step(p.y, j)}});
      }
    }
  }
  return f;
}

using fuzz::lattice_circle;  // all integer points of x^2 + y^2 = r^2

template <class Rng>
std::array<std::size_t, 4> distinct4(Rng& rng, std::size_t n) {
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::array<std::size_t, 4> i{};
  for (int k = 0; k < 4; ++k) {
    bool fresh;
    do {
      i[k] = pick(rng);
      fresh = true;
      for (int m = 0; m < k; ++m) fresh = fresh && i[m] != i[k];
    } while (!fresh);
  }
  return i;
}

// Quadruples (and triples) of exactly cocircular integer points: every incircle is zero.
inline Family lattice_cocircular(int64_t r, int count, uint64_t seed) {
  Family f{"lattice circle r=" + std::to_string(r), {}, {}};
  const auto pts = lattice_circle(r);
  std::mt19937_64 rng(seed);
  for (int q = 0; q < count; ++q) {
    const auto i = distinct4(rng, pts.size());
    f.quads.push_back({pts[i[0]], pts[i[1]], pts[i[2]], pts[i[3]]});
    f.triples.push_back({pts[i[0]], pts[i[1]], pts[i[2]]});
  }
  return f;
}

// Small-integer near-degeneracies, which (unlike rounded points) stay exact when scaled deep
// into the subnormals: lattice-circle quadruples with the last point moved by one unit or not
// at all, and triples on a line of slope 3/7 with one point moved by one unit or not at all.
inline Family lattice_perturbed(int count, uint64_t seed) {
  Family f{"perturbed lattice", {}, {}};
  const auto pts = lattice_circle(32045);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> step(-1, 1), t(-70000, 70000);
  for (int q = 0; q < count; ++q) {
    const auto i = distinct4(rng, pts.size());
    const Point d{pts[i[3]].x + step(rng), pts[i[3]].y + step(rng)};
    f.quads.push_back({pts[i[0]], pts[i[1]], pts[i[2]], d});
    auto on_line = [&](int wobble) {
      const int k = t(rng);
      return Point{7.0 * k, 3.0 * k + wobble};
    };
    f.triples.push_back({on_line(0), on_line(step(rng)), on_line(0)});
  }
  return f;
}

// Points rounded from (cos t, sin t): near-cocircular, and nearly never exactly.
inline Family rounded_circle(int count, uint64_t seed) {
  Family f{"rounded unit circle", {}, {}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  auto point = [&] {
    const double t = angle(rng);
    return Point{std::cos(t), std::sin(t)};
  };
  for (int q = 0; q < count; ++q) {
    f.quads.push_back({point(), point(), point(), point()});
    f.triples.push_back({point(), point(), point()});
  }
  return f;
}

inline Family uniform(int count, uint64_t seed) {
  Family f{"uniform [0,1)^2", {}, {}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto point = [&] { return Point{u(rng), u(rng)}; };
  for (int q = 0; q < count; ++q) {
    f.quads.push_back({point(), point(), point(), point()});
    f.triples.push_back({point(), point(), point()});
  }
  return f;
}

// Coordinates drawn from the extremes of the double range (and some ordinary values), mixed
// freely within one query: the least subnormal beside DBL_MAX and so on.
inline Family extreme_mix(int count, uint64_t seed) {
  Family f{"mixed extreme magnitudes", {}, {}};
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double values[] = {0,         tiny,        -tiny,      3 * tiny,  DBL_MIN,
                           -DBL_MIN,  DBL_MAX,     -DBL_MAX,   DBL_MAX / 3, 1,
                           -1,        0x1p-600,    0x1p600,    -0x1p300,  0x1.8p-1060,
                           DBL_MAX - std::ldexp(1.0, 970), 1e-300, 1e300};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, std::size(values) - 1);
  auto point = [&] { return Point{values[pick(rng)], values[pick(rng)]}; };
  for (int q = 0; q < count; ++q) {
    f.quads.push_back({point(), point(), point(), point()});
    f.triples.push_back({point(), point(), point()});
  }
  return f;
}

// Large coordinates with small offsets: 2^40 + [0,1), and exactly cocircular lattice points
// scaled by 2^-8 and translated by 2^40 + 1/4 (exact; their differences stay exact too).
inline Family offset_2_40(int count, uint64_t seed) {
  Family f{"2^40 + [0,1) offsets", {}, {}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double base = 0x1p40;
  auto point = [&] { return Point{base + u(rng), base + u(rng)}; };
  for (int q = 0; q < count; ++q) {
    f.quads.push_back({point(), point(), point(), point()});
    f.triples.push_back({point(), point(), point()});
  }
  const auto pts = lattice_circle(65);
  for (int q = 0; q < count; ++q) {
    auto i = distinct4(rng, pts.size());
    Quad quad;
    for (int k = 0; k < 4; ++k) quad[k] = {pts[i[k]].x * 0x1p-8 + base + 0.25, pts[i[k]].y * 0x1p-8 + base};
    f.quads.push_back(quad);
    f.triples.push_back({quad[0], quad[1], quad[2]});
  }
  return f;
}

// Exactly degenerate queries whose coordinate differences are NOT exact in floating point (so the
// cheap "all differences exact" shortcut cannot decide them): triples on the lines y = x and
// y = -x, and quadruples on isosceles trapezoids (-p, h), (p, h), (-r, k), (r, k), which are
// always cocircular (both chords have the perpendicular bisector x = 0). Coordinates have
// random mantissas and exponents in [-e, e], so p + r and h - k typically need more than 53 bits.
inline Family inexact_degenerate(int count, int e, uint64_t seed) {
  Family f{"inexact degenerate, exponents +-" + std::to_string(e), {}, {}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mant(1, 2);
  std::uniform_int_distribution<int> expo(-e, e);
  std::uniform_int_distribution<int> coin(0, 1);
  auto coord = [&] { return (coin(rng) ? 1 : -1) * std::ldexp(mant(rng), expo(rng)); };
  for (int q = 0; q < count; ++q) {
    const double sgn = coin(rng) ? 1 : -1;
    const double s = coord(), t = coord(), w = coord();
    f.triples.push_back({Point{s, sgn * s}, Point{t, sgn * t}, Point{w, sgn * w}});
    const double p = std::fabs(coord()), r = std::fabs(coord()), h = coord(), k = coord();
    Quad quad{Point{-p, h}, Point{p, h}, Point{r, k}, Point{-r, k}};
    std::shuffle(quad.begin(), quad.end(), rng);
    f.quads.push_back(quad);
  }
  return f;
}

// Nearly degenerate queries whose roundoff is as large as plain evaluation ever makes it:
// points rounded from random lines y = m·x + q and from random circles (random centre, radius and
// scale), so the differences, products and sums all round. These are the queries that test the
// filter's error bound: a bound a few times too small certifies wrong signs here.
inline Family rounded_curves(int count, uint64_t seed) {
  Family f{"rounded random lines and circles", {}, {}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> expo(-8, 8);
  for (int n = 0; n < count; ++n) {
    const double scale = std::ldexp(1.0, expo(rng));
    const double m = u(rng) * 4, q = u(rng) * scale;
    auto on_line = [&] {
      const double x = u(rng) * scale;
      return Point{x, m * x + q};
    };
    f.triples.push_back({on_line(), on_line(), on_line()});
    const double cx = u(rng) * scale, cy = u(rng) * scale, r = (u(rng) + 1.5) * scale;
    auto on_circle = [&] {
      const double t = u(rng) * M_PI;
      return Point{cx + r * std::cos(t), cy + r * std::sin(t)};
    };
    f.quads.push_back({on_circle(), on_circle(), on_circle(), on_circle()});
  }
  return f;
}

// Any finite double, drawn by its bit pattern.
inline Family random_bits(int count, uint64_t seed) {
  Family f{"random bit patterns", {}, {}};
  std::mt19937_64 rng(seed);
  auto coord = [&] {
    double v;
    do v = std::bit_cast<double>(rng()); while (!std::isfinite(v));
    return v;
  };
  auto point = [&] { return Point{coord(), coord()}; };
  for (int q = 0; q < count; ++q) {
    f.quads.push_back({point(), point(), point(), point()});
    f.triples.push_back({point(), point(), point()});
  }
  return f;
}

// p · 2^k when that is exact for both coordinates (no bit lost to underflow, no overflow).
inline bool scale_exactly(const Point& p, int k, Point& out) {
  out = {std::ldexp(p.x, k), std::ldexp(p.y, k)};
  return std::isfinite(out.x) && std::isfinite(out.y) && std::ldexp(out.x, -k) == p.x &&
         std::ldexp(out.y, -k) == p.y;
}

template <std::size_t N>
bool scale_exactly(const std::array<Point, N>& q, int k, std::array<Point, N>& out) {
  for (std::size_t i = 0; i < N; ++i) {
    if (!scale_exactly(q[i], k, out[i])) return false;
  }
  return true;
}

// p + t when the sum is exact in both coordinates (TwoSum's roundoff is zero).
inline bool translate_exactly(const Point& p, const Point& t, Point& out) {
  auto exact = [](double a, double b, double& s) {
    s = a + b;
    const double bv = s - a, av = s - bv;
    return std::isfinite(s) && (a - av) + (b - bv) == 0;
  };
  return exact(p.x, t.x, out.x) && exact(p.y, t.y, out.y);
}

template <std::size_t N>
bool translate_exactly(const std::array<Point, N>& q, const Point& t, std::array<Point, N>& out) {
  for (std::size_t i = 0; i < N; ++i) {
    if (!translate_exactly(q[i], t, out[i])) return false;
  }
  return true;
}

}  // namespace circumspect::test
