#include "fuzz/generators.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "fuzz/pslg_families.h"
#include "fuzz/random_stream.h"

namespace circumspect::fuzz {
namespace {

using detail::Stream;

Input of_points(std::vector<Point> points) {
  Input in;
  in.points = std::move(points);
  return in;
}

// The side of the smallest square grid with at least n points.
std::size_t side_for(std::size_t n) {
  auto k = std::size_t(std::sqrt(double(n)));
  while (k * k < n) ++k;
  return std::max<std::size_t>(2, k);
}

Input uniform(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p(n);
  for (auto& q : p) q = {s.unit(), s.unit()};
  return of_points(std::move(p));
}

Input grid(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::size_t k = side_for(n);
  std::vector<Point> p;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k && p.size() < n; ++j) p.push_back({double(i), double(j)});
  s.shuffle(p);
  return of_points(std::move(p));
}

// The integer grid rotated by the exact lattice rotation (3/5, 4/5) and scaled by 5: integer
// coordinates again, every square still a square, every cocircularity kept.
Input grid_rotated(std::size_t n, uint64_t seed) {
  Input in = grid(n, seed);
  for (auto& q : in.points) q = {3 * q.x - 4 * q.y, 4 * q.x + 3 * q.y};
  return in;
}

Input grid_duplicates(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Input in = grid(n * 2 / 3 + (n > 0), seed);
  in.points.resize(std::min(in.points.size(), n));
  while (in.points.size() < n) in.points.push_back(in.points[s.below(in.points.size())]);
  s.shuffle(in.points);
  return in;
}

// r = 5·13·17·29 = 32045 has 324 lattice points on its circle.
Input lattice_circles(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p = lattice_circle(32045);
  s.shuffle(p);
  if (p.size() > n) p.resize(n);
  return of_points(std::move(p));
}

// Concentric lattice circles of radii with many representations (5, 25, 65, 325, 1105, 5525,
// 32045), plus the centre: cocircular quadruples everywhere, at several scales.
Input nested_circles(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p{{0, 0}};
  for (int64_t r : {5, 25, 65, 325, 1105, 5525, 32045}) {
    auto c = lattice_circle(r);
    p.insert(p.end(), c.begin(), c.end());
  }
  s.shuffle(p);
  if (p.size() > n) p.resize(n);
  return of_points(std::move(p));
}

// Axis-aligned rectangles: the four corners of each are exactly cocircular.
Input rectangles(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p;
  while (p.size() < n) {
    double x0 = double(s.between(-1000, 1000)), y0 = double(s.between(-1000, 1000));
    double w = double(s.between(1, 300)), h = double(s.between(1, 300));
    for (Point q : {Point{x0, y0}, Point{x0 + w, y0}, Point{x0 + w, y0 + h}, Point{x0, y0 + h}})
      if (p.size() < n) p.push_back(q);
  }
  return of_points(std::move(p));
}

// All on one line of dyadic slope 3/4 (exactly collinear in doubles).
Input collinear(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p(n);
  for (auto& q : p) {
    double t = double(s.between(-(1 << 20), 1 << 20));
    q = {t * 4, t * 3};
  }
  return of_points(std::move(p));
}

// A convex polygon's sides carry many collinear points: a square with points along every side,
// and random points inside.
Input collinear_hull(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p;
  std::size_t per_side = std::max<std::size_t>(1, n / 8);
  for (std::size_t i = 0; i < per_side; ++i) {
    double t = double(i) / double(per_side) * 1024;  // multiples of 2^-k: exact
    t = std::ldexp(std::floor(std::ldexp(t, 20)), -20);
    p.insert(p.end(), {{t, 0}, {1024, t}, {1024 - t, 1024}, {0, 1024 - t}});
  }
  while (p.size() < n) p.push_back({1 + s.unit() * 1022, 1 + s.unit() * 1022});
  if (p.size() > n) p.resize(n);
  s.shuffle(p);
  return of_points(std::move(p));
}

// Points on lines x = c and y = c (shared coordinates), and on lines of slope ±1 and 1/2.
Input exact_lines(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p(n);
  for (auto& q : p) {
    double t = std::ldexp(double(s.between(-(1 << 16), 1 << 16)), -8);
    double c = double(s.between(-4, 4));
    switch (s.below(4)) {
      case 0: q = {c, t}; break;
      case 1: q = {t, c}; break;
      case 2: q = {t, t + c}; break;
      default: q = {t, t / 2 - c}; break;
    }
  }
  return of_points(std::move(p));
}

// Kettner et al.: a grid of ulp steps around (0.5, 0.5) plus points of the diagonal y = x far
// away, so that near-collinear triples are everywhere.
Input kettner(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p{{12, 12}, {24, 24}, {-7, -7}};
  std::size_t k = side_for(n);
  for (std::size_t i = 0; i < k && p.size() < n; ++i)
    for (std::size_t j = 0; j < k && p.size() < n; ++j)
      p.push_back({0.5 + double(i) * 0x1p-53, 0.5 + double(j) * 0x1p-53});
  s.shuffle(p);
  if (p.size() > n) p.resize(n);
  return of_points(std::move(p));
}

// Rounded points of a circle: every quadruple is nearly, not exactly, cocircular.
Input rounded_circle(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p(n);
  for (auto& q : p) {
    double a = s.unit() * 2 * M_PI;
    q = {std::cos(a), std::sin(a)};
  }
  return of_points(std::move(p));
}

// A uniform square of side 1 at 2^40: every coordinate keeps only 12 bits below the unit.
Input large_offset(std::size_t n, uint64_t seed) {
  Input in = uniform(n, seed);
  for (auto& q : in.points) q = {0x1p40 + q.x, 0x1p40 + q.y};
  return in;
}

Input scaled(std::size_t n, uint64_t seed, int exponent) {
  Input in = grid(n, seed);
  Stream s(seed ^ 0x5ca1e);
  // A grid of integers below 2^10 plus jitter in the last bits, all times 2^exponent.
  for (auto& q : in.points) q = {std::ldexp(q.x + s.unit() * 0x1p-30, exponent),
                                 std::ldexp(q.y + s.unit() * 0x1p-30, exponent)};
  return in;
}
Input tiny(std::size_t n, uint64_t seed) { return scaled(n, seed, -1040); }  // subnormals
Input small(std::size_t n, uint64_t seed) { return scaled(n, seed, -1000); }  // ~1e-300
Input huge(std::size_t n, uint64_t seed) { return scaled(n, seed, 1000); }   // ~1e300
// ~1e150: coordinates are harmless, but incircle's fourth-degree products overflow.
Input e150(std::size_t n, uint64_t seed) { return scaled(n, seed, 500); }

// Coordinates from a few values around zero: both signed zeros (equal as numbers, so -0.0 and
// +0.0 copies are duplicates), the smallest subnormals of both signs and ±1. Collinear triples
// and exact duplicates everywhere.
Input signed_zeros(std::size_t n, uint64_t seed) {
  Stream s(seed);
  static constexpr double values[] = {-1, -0x1p-1073, -0x1p-1074, -0.0, 0.0, 0x1p-1074, 0x1p-1073, 1};
  std::vector<Point> p(n);
  for (auto& q : p) q = {values[s.below(8)], values[s.below(8)]};
  return of_points(std::move(p));
}

// Magnitudes from 2^-500 to 2^500 in one set, along rays from the origin.
Input mixed_magnitudes(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p(n);
  for (auto& q : p) q = {std::ldexp(s.unit() - 0.5, int(s.between(-500, 500))),
                         std::ldexp(s.unit() - 0.5, int(s.between(-500, 500)))};
  return of_points(std::move(p));
}

// Tight clusters: groups of points within a few ulps of each other.
Input clusters(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p;
  while (p.size() < n) {
    Point c{s.unit(), s.unit()};
    for (int i = 0; i < 16 && p.size() < n; ++i)
      p.push_back({c.x + double(s.between(-8, 8)) * 0x1p-52, c.y + double(s.between(-8, 8)) * 0x1p-52});
  }
  return of_points(std::move(p));
}

// Convex position: points of the parabola y = x² on integers, exact.
Input convex(std::size_t n, uint64_t seed) {
  Stream s(seed);
  std::vector<Point> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    double x = double(i) - double(n / 2);
    p[i] = {x, x * x};
  }
  s.shuffle(p);
  return of_points(std::move(p));
}

// A mixture: a grid, a rounded (so nearly cocircular) lattice circle, exact lines and uniform
// points, in one set of magnitudes around 8.
Input mixture(std::size_t n, uint64_t seed) {
  std::size_t q = std::max<std::size_t>(1, n / 4);
  std::vector<Point> all = grid(q, seed).points;
  for (Point p : lattice_circles(q, seed + 1).points) all.push_back({p.x / 32045 * 8, p.y / 32045 * 8});
  for (Point p : exact_lines(q, seed + 2).points) all.push_back(p);
  for (Point p : uniform(n, seed + 3).points) all.push_back({p.x * 8, p.y * 8});
  all.resize(n);
  return of_points(std::move(all));
}

}  // namespace

std::vector<Point> lattice_circle(int64_t r) {
  std::vector<Point> out;
  for (int64_t x = -r; x <= r; ++x) {
    int64_t y2 = r * r - x * x;
    // The rounded square root corrected to the exact integer one, so that no lattice point is
    // missed or invented whatever sqrt's rounding.
    auto y = int64_t(std::llround(std::sqrt(double(y2))));
    while (y * y > y2) --y;
    while ((y + 1) * (y + 1) <= y2) ++y;
    if (y * y != y2) continue;
    out.push_back({double(x), double(y)});
    if (y != 0) out.push_back({double(x), double(-y)});
  }
  return out;
}

const std::vector<Family>& families() {
  static const std::vector<Family> all = [] {
    std::vector<Family> out = {
      {"uniform", "uniform random in [0,1)^2", uniform},
      {"grid", "integer grid, shuffled", grid},
      {"grid-rotated", "integer grid under the exact lattice rotation (3/5, 4/5), times 5", grid_rotated},
      {"grid-duplicates", "integer grid with shuffled duplicate points", grid_duplicates},
      {"lattice-circle", "integer points of x^2+y^2=32045^2 (exactly cocircular)", lattice_circles},
      {"nested-circles", "concentric exact lattice circles, radii 5 ... 32045, and the centre", nested_circles},
      {"rectangles", "corners of axis-aligned rectangles (each four cocircular)", rectangles},
      {"collinear", "all points on one line of dyadic slope", collinear},
      {"collinear-hull", "a square with many points along each side, random inside", collinear_hull},
      {"exact-lines", "points on horizontal, vertical and dyadic-slope lines", exact_lines},
      {"kettner", "ulp grid around (0.5, 0.5) with far points of y = x (Kettner et al.)", kettner},
      {"rounded-circle", "rounded points of the unit circle (nearly cocircular)", rounded_circle},
      {"large-offset", "uniform square of side 1 at 2^40", large_offset},
      {"tiny", "jittered grid scaled by 2^-1040 (subnormal)", tiny},
      {"small", "jittered grid scaled by 2^-1000 (about 1e-300)", small},
      {"huge", "jittered grid scaled by 2^1000 (about 1e300)", huge},
      {"e150", "jittered grid scaled by 2^500 (about 1e150: incircle products overflow)", e150},
      {"signed-zeros", "coordinates among -1, -0, +0, 1 and the smallest subnormals", signed_zeros},
      {"mixed-magnitudes", "coordinates from 2^-500 to 2^500 in one set", mixed_magnitudes},
      {"clusters", "tight clusters of points a few ulps apart", clusters},
      {"convex", "integer points of the parabola y = x^2 (convex position)", convex},
      {"mixture", "grid, rounded lattice circle, exact lines and uniform points together", mixture},
    };
    for (const Family& f : detail::pslg_families()) out.push_back(f);
    return out;
  }();
  return all;
}

const Family* find_family(std::string_view name) {
  for (const auto& f : families())
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace circumspect::fuzz
