#include "fuzz/pslg_families.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "fuzz/random_stream.h"
#include "oracle/exact.h"

// Every family returns exactly n points. Where a family's structure comes in pieces (a hole, a
// star, a bundle), the pieces are laid out in separate cells of a grid, so that pieces cannot
// interact except as the family intends; points left over when the next piece does not fit are
// placed where they touch nothing (or, for the families about points on segments, anywhere).
// Coordinates are integers wherever the degeneracy must be exact; rounded doubles where the
// point is rounding (crossings, near-crossings, shallow angles). Points are shuffled at the end,
// segment indices renumbered with them.

namespace circumspect::fuzz::detail {
namespace {

int orient(const Point& a, const Point& b, const Point& c) { return oracle::orient2d(a, b, c); }

bool in_box(const Point& a, const Point& b, const Point& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// p on the closed segment ab (exact: collinear, and inside the box, where comparisons are exact).
bool on_segment(const Point& a, const Point& b, const Point& p) {
  return in_box(a, b, p) && orient(a, b, p) == 0;
}

// Whether ab and cd share a point other than a common endpoint: a proper crossing, an endpoint
// of one inside the other, a collinear overlap, or the same segment twice. Without a proper
// crossing, two segments meet only where an endpoint of one lies on the other.
bool interfere(const Point& a, const Point& b, const Point& c, const Point& d) {
  if ((a == c && b == d) || (a == d && b == c)) return true;
  int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  auto touches = [](const Point& e, const Point& p, const Point& q) {
    return e != p && e != q && on_segment(p, q, e);
  };
  return touches(c, a, b) || touches(d, a, b) || touches(a, c, d) || touches(b, c, d);
}

// The input under construction.
struct Builder {
  Input in;
  uint32_t point(Point p) {
    in.points.push_back(p);
    return uint32_t(in.points.size() - 1);
  }
  void segment(uint32_t a, uint32_t b) { in.segments.push_back({a, b}); }
  std::size_t size() const { return in.points.size(); }
};

// Shuffles the points (renumbering the segments) and the order of the segments.
Input shuffled(Input in, Stream& s) {
  std::vector<uint32_t> where(in.points.size());
  for (uint32_t i = 0; i < where.size(); ++i) where[i] = i;
  s.shuffle(where);
  std::vector<Point> points(in.points.size());
  for (std::size_t i = 0; i < where.size(); ++i) points[where[i]] = in.points[i];
  in.points = std::move(points);
  for (Segment& seg : in.segments) seg = {where[seg[0]], where[seg[1]]};
  s.shuffle(in.segments);
  return in;
}

// The side of the smallest square grid of cells with at least `cells` cells.
std::size_t cells_for(std::size_t cells) {
  auto m = std::size_t(std::sqrt(double(cells)));
  while (m * m < cells) ++m;
  return std::max<std::size_t>(1, m);
}

// A segment is accepted only when it meets no accepted segment and no point of the set except
// at its own endpoints (interfere, on_segment: exact). Points and segments are bucketed in an
// m × m grid over [0, 1)²; two segments that meet have overlapping boxes, and overlapping
// boxes share a cell, because the cell of a coordinate is a monotone function of it. So each
// candidate is tested only against what its box's cells hold: O(1) work for short segments.
class CleanSegments {
 public:
  CleanSegments(const std::vector<Point>& points, std::size_t m)
      : points_(points), m_(m), points_in_(m * m), segments_in_(m * m) {
    for (uint32_t i = 0; i < points.size(); ++i)
      points_in_[cell(points[i].x) * m_ + cell(points[i].y)].push_back(i);
  }

  bool try_add(uint32_t a, uint32_t b) {
    const Point &p = points_[a], &q = points_[b];
    if (p == q) return false;
    std::size_t x0 = cell(std::min(p.x, q.x)), x1 = cell(std::max(p.x, q.x));
    std::size_t y0 = cell(std::min(p.y, q.y)), y1 = cell(std::max(p.y, q.y));
    for (std::size_t x = x0; x <= x1; ++x)
      for (std::size_t y = y0; y <= y1; ++y) {
        for (uint32_t i : points_in_[x * m_ + y])
          if (points_[i] != p && points_[i] != q && on_segment(p, q, points_[i])) return false;
        for (uint32_t k : segments_in_[x * m_ + y]) {
          const Segment& s = accepted_[k];
          if (interfere(p, q, points_[s[0]], points_[s[1]])) return false;
        }
      }
    accepted_.push_back({a, b});
    for (std::size_t x = x0; x <= x1; ++x)
      for (std::size_t y = y0; y <= y1; ++y) segments_in_[x * m_ + y].push_back(accepted_.size() - 1);
    return true;
  }

  // The points of the cell at (cx, cy), or none outside the grid.
  const std::vector<uint32_t>& points_in(int64_t cx, int64_t cy) const {
    static const std::vector<uint32_t> none;
    if (cx < 0 || cy < 0 || cx >= int64_t(m_) || cy >= int64_t(m_)) return none;
    return points_in_[std::size_t(cx) * m_ + std::size_t(cy)];
  }
  std::size_t cell(double v) const {
    return std::min(m_ - 1, std::size_t(std::max(0.0, std::floor(v * double(m_)))));
  }
  std::vector<Segment> take() { return std::move(accepted_); }
  std::size_t accepted() const { return accepted_.size(); }

 private:
  const std::vector<Point>& points_;
  std::size_t m_;
  std::vector<std::vector<uint32_t>> points_in_, segments_in_;
  std::vector<Segment> accepted_;
};

std::vector<Point> uniform_points(std::size_t n, Stream& s) {
  std::vector<Point> p(n);
  for (Point& q : p) q = {s.unit(), s.unit()};
  return p;
}

// A random point of the 3 × 3 cells around p's cell, or p's own index when there is none.
uint32_t near_neighbour(const CleanSegments& grid, const Point& p, uint32_t self, Stream& s) {
  int64_t cx = int64_t(grid.cell(p.x)) + s.between(-1, 1), cy = int64_t(grid.cell(p.y)) + s.between(-1, 1);
  const std::vector<uint32_t>& there = grid.points_in(cx, cy);
  return there.empty() ? self : there[s.below(there.size())];
}

// A random matching of uniform points, each point paired with a random point of a nearby cell
// (about 8 points a cell), the pair dropped when it meets a segment already kept.
Input random_segments(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Input in;
  in.points = uniform_points(n, s);
  CleanSegments grid(in.points, cells_for(n / 8));
  std::vector<uint32_t> order(n);
  for (uint32_t i = 0; i < n; ++i) order[i] = i;
  s.shuffle(order);
  std::vector<bool> matched(n, false);
  for (uint32_t i : order) {
    if (matched[i]) continue;
    uint32_t j = near_neighbour(grid, in.points[i], i, s);
    if (j == i || matched[j] || !grid.try_add(i, j)) continue;
    matched[i] = matched[j] = true;
  }
  in.segments = grid.take();
  return shuffled(std::move(in), s);
}

// n uniform points and about n/10 segments between near neighbours (one point a cell), which
// may share endpoints but meet nowhere else: the benchmark's PSLG at 10^5 points.
Input points_segments(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Input in;
  in.points = uniform_points(n, s);
  CleanSegments grid(in.points, cells_for(n / 2));
  std::size_t want = n / 10;
  for (std::size_t tries = 0; grid.accepted() < want && tries < 4 * want; ++tries) {
    auto i = uint32_t(s.below(n));
    uint32_t j = near_neighbour(grid, in.points[i], i, s);
    if (j != i) grid.try_add(i, j);
  }
  in.segments = grid.take();
  return shuffled(std::move(in), s);
}

// A point of the cell at (16·cx, 16·cy) that lies on no piece: offsets 1 … 15 in a free cell;
// in any cell, the column at offset 1, which pieces (offsets 2 … 14) never reach.
Point spare_point(std::size_t m, const std::vector<bool>& used, Stream& s) {
  std::size_t c = s.below(m * m);
  double x = double(16 * (c / m)), y = double(16 * (c % m));
  if (!used[c]) return {x + double(s.between(1, 15)), y + double(s.between(1, 15))};
  return {x + 1, y + double(s.between(1, 15))};
}

// The square [0, 16m]² as a counter-clockwise loop with a vertex every 16 units (collinear
// boundary vertices); returns the vertex indices in loop order.
std::vector<uint32_t> square_loop(Builder& b, std::size_t m) {
  std::vector<uint32_t> loop;
  double side = double(16 * m);
  for (std::size_t k = 0; k < 4 * m; ++k) {
    double t = double(16 * (k % m));
    Point p = k < m ? Point{t, 0} : k < 2 * m ? Point{side, t} : k < 3 * m ? Point{side - t, side}
                                                                           : Point{0, side - t};
    loop.push_back(b.point(p));
  }
  for (std::size_t k = 0; k < loop.size(); ++k) b.segment(loop[k], loop[(k + 1) % loop.size()]);
  return loop;
}

// The grid of cells for a square domain: m with 4m boundary points and room for pieces.
std::size_t domain_cells(std::size_t n) {
  return std::max<std::size_t>(1, std::size_t(std::sqrt(double(n) / 8)));
}

// A square domain with polygonal holes in some of its cells: triangles, diamonds and octagons
// around the cell's centre, each a loop of segments; each hole's seed is that centre, strictly
// inside it (the shapes are symmetric about it, or a triangle whose centroid it is).
Input polygon_holes(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  std::size_t m = domain_cells(n);
  std::vector<bool> used(m * m, false);
  if (n >= 4 * m) {
    square_loop(b, m);
    std::vector<std::size_t> cells(m * m);
    for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = c;
    s.shuffle(cells);
    for (std::size_t c : cells) {
      if (b.size() > 4 * m && s.below(3) != 0) continue;  // the first hole always, then a third
      double cx = double(16 * (c / m) + 8), cy = double(16 * (c % m) + 8), r = double(s.between(1, 3));
      const std::vector<Point> triangle = {{-2 * r, -r}, {2 * r, -r}, {0, 2 * r}};  // centroid (0, 0)
      std::vector<Point> shape = triangle;
      switch (s.below(3)) {
        case 0: break;
        case 1: shape = {{2 * r, 0}, {0, 2 * r}, {-2 * r, 0}, {0, -2 * r}}; break;
        default:
          shape = {{2 * r, -r}, {2 * r, r}, {r, 2 * r}, {-r, 2 * r},
                   {-2 * r, r}, {-2 * r, -r}, {-r, -2 * r}, {r, -2 * r}};
      }
      if (b.size() + shape.size() > n) shape = triangle;  // the smallest hole, where room is short
      if (b.size() + shape.size() > n) continue;
      uint32_t first = uint32_t(b.size());
      for (const Point& p : shape) b.point({cx + p.x, cy + p.y});
      for (uint32_t k = 0; k < shape.size(); ++k)
        b.segment(first + k, first + (k + 1) % uint32_t(shape.size()));
      b.in.holes.push_back({cx, cy});
      used[c] = true;
    }
  }
  while (b.size() < n) b.point(spare_point(m, used, s));
  return shuffled(std::move(b.in), s);
}

// A square domain with cracks: slits from boundary vertices inward (perpendicular to the side,
// on the cell lines) and segments inside cells, some split by a middle vertex (a chain).
Input crack(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  std::size_t m = domain_cells(n);
  std::vector<bool> used(m * m, false);
  if (n >= 4 * m) {
    std::vector<uint32_t> loop = square_loop(b, m);
    // Inward normals of the sides, in loop order (bottom, right, top, left).
    static constexpr std::array<Point, 4> inward = {Point{0, 1}, Point{-1, 0}, Point{0, -1}, Point{1, 0}};
    for (std::size_t k = 0; k < loop.size() && b.size() < n; ++k) {
      if (k % m == 0 || s.below(3) != 0) continue;  // no slit at a corner
      Point from = b.in.points[loop[k]];
      double len = double(s.between(4, 12));
      const Point& d = inward[k / m];
      b.segment(loop[k], b.point({from.x + d.x * len, from.y + d.y * len}));
    }
    std::vector<std::size_t> cells(m * m);
    for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = c;
    s.shuffle(cells);
    for (std::size_t c : cells) {
      if (c != cells[0] && s.below(3) != 0) continue;  // the first cell always, then a third
      if (b.size() + 3 > n) break;
      double x = double(16 * (c / m)), y = double(16 * (c % m));
      // Even offsets, so that the midpoint is a lattice point too.
      Point p{x + 2 * double(s.between(1, 7)), y + 2 * double(s.between(1, 7))}, q = p;
      while (q == p) q = {x + 2 * double(s.between(1, 7)), y + 2 * double(s.between(1, 7))};
      uint32_t a = b.point(p), e = b.point(q);
      if (s.coin()) {
        uint32_t mid = b.point({(p.x + q.x) / 2, (p.y + q.y) / 2});
        b.segment(a, mid);
        b.segment(mid, e);
      } else {
        b.segment(a, e);
      }
      used[c] = true;
    }
  }
  while (b.size() < n) b.point(spare_point(m, used, s));
  return shuffled(std::move(b.in), s);
}

// A primitive integer direction with components in [-3, 3].
Point small_direction(Stream& s) {
  for (;;) {
    auto dx = s.between(-3, 3), dy = s.between(-3, 3);
    if ((dx != 0 || dy != 0) && std::gcd(dx, dy) == 1) return {double(dx), double(dy)};
  }
}

// One lattice segment per cell (side 64), with the lattice points strictly between its ends as
// input points of their own: every segment passes exactly through input vertices.
Input through_vertices(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  std::size_t m = cells_for(std::max<std::size_t>(1, n / 4));
  for (std::size_t c = 0; c < m * m && b.size() < n; ++c) {
    Point base{double(64 * (c / m) + 32), double(64 * (c % m) + 32)};
    Point v = small_direction(s);
    auto k = std::size_t(s.between(2, 6));
    if (b.size() + k + 1 > n) k = n - b.size() - 1;
    if (k == 0) {
      b.point(base);
      continue;
    }
    uint32_t first = uint32_t(b.size());
    for (std::size_t j = 0; j <= k; ++j) b.point({base.x + double(j) * v.x, base.y + double(j) * v.y});
    b.segment(first, first + uint32_t(k));
  }
  while (b.size() < n) b.point({double(s.between(0, 64 * int64_t(m))), double(s.between(0, 64 * int64_t(m)))});
  return shuffled(std::move(b.in), s);
}

// Per cell a lattice line with 3 … 8 points on it and segments between random pairs of them:
// collinear segments that overlap, contain one another, pass through the line's other points,
// and now and then repeat (reversed) or have zero length (both of which a CDT drops).
Input collinear_overlap(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  std::size_t m = cells_for(std::max<std::size_t>(1, n / 5));
  for (std::size_t c = 0; c < m * m && b.size() < n; ++c) {
    Point base{double(64 * (c / m) + 32), double(64 * (c % m) + 32)};
    Point v = small_direction(s);
    std::vector<int64_t> ts;
    auto count = std::min<std::size_t>(std::size_t(s.between(3, 8)), n - b.size());
    while (ts.size() < count) {
      int64_t t = s.between(-6, 6);
      if (std::find(ts.begin(), ts.end(), t) == ts.end()) ts.push_back(t);
    }
    uint32_t first = uint32_t(b.size());
    for (int64_t t : ts) b.point({base.x + double(t) * v.x, base.y + double(t) * v.y});
    if (count < 2) continue;
    for (std::size_t k = 0; k < count; ++k) {
      auto i = uint32_t(s.below(count)), j = uint32_t(s.below(count));
      if (i == j && s.below(4) != 0) j = (i + 1) % uint32_t(count);
      b.segment(first + i, first + j);
      if (s.below(6) == 0) b.segment(first + j, first + i);
    }
  }
  // Points to spare: lattice points anywhere, on a segment now and then.
  while (b.size() < n) b.point({double(s.between(0, 64 * int64_t(m))), double(s.between(0, 64 * int64_t(m)))});
  return shuffled(std::move(b.in), s);
}

// Stars of 2 … 6 crossing segments per cell (side 64). Exact stars: lattice segments whose
// midpoints are all the cell's centre (so they cross at one representable point, sometimes an
// input vertex too). Rounded stars: random directions through points near the centre, so the
// crossings are pairwise distinct and their coordinates rounded.
Input crossing_stars(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  std::size_t m = cells_for(std::max<std::size_t>(1, n / 8));
  for (std::size_t c = 0; c < m * m && b.size() < n; ++c) {
    Point centre{double(64 * (c / m) + 32), double(64 * (c % m) + 32)};
    auto arms = std::min<std::size_t>(std::size_t(s.between(2, 6)), (n - b.size()) / 2);
    if (arms == 0) break;
    bool exact = c == 0 || s.coin();  // the first star exact: every family instance crosses
    std::vector<Point> directions;
    while (directions.size() < arms) {
      Point d;
      if (exact) {
        d = {double(s.between(-20, 20)), double(s.between(-20, 20))};
      } else {
        double angle = s.unit() * M_PI;
        d = {20 * std::cos(angle), 20 * std::sin(angle)};
      }
      // Pairwise not parallel (exactly), so that every two arms of an exact star cross.
      bool parallel = d == Point{0, 0};
      for (const Point& e : directions) parallel = parallel || orient({0, 0}, d, e) == 0;
      if (!parallel) directions.push_back(d);
    }
    for (const Point& d : directions) {
      Point mid = centre;
      if (!exact) mid = {centre.x + s.unit() - 0.5, centre.y + s.unit() - 0.5};
      b.segment(b.point({mid.x - d.x, mid.y - d.y}), b.point({mid.x + d.x, mid.y + d.y}));
    }
    if (exact && b.size() < n && s.below(3) == 0) b.point(centre);
  }
  while (b.size() < n) b.point({double(s.between(0, 64 * int64_t(m))), 0.5});
  return shuffled(std::move(b.in), s);
}

// Moves v by `steps` units in the last place.
double nudged(double v, int steps) {
  for (; steps > 0; --steps) v = std::nextafter(v, INFINITY);
  for (; steps < 0; ++steps) v = std::nextafter(v, -INFINITY);
  return v;
}

// Per cell a base segment of random slope, and 1 … 4 segments nearly perpendicular to it that
// end a few ulps from it: on the side of their other end (no crossing) or past it (a crossing
// a few ulps from the end). The side is decided exactly: the end is moved ulp by ulp until
// orient2d says it is there, then 0 … 2 ulps further.
Input near_crossing(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  std::size_t m = cells_for(std::max<std::size_t>(1, n / 6));
  // Cells of side 5: a piece reaches from -0.03 to 4.03 in its cell, so pieces stay apart.
  for (std::size_t c = 0; c < m * m && b.size() + 4 <= n; ++c) {
    Point corner{double(5 * (c / m)), double(5 * (c % m))};
    Point p{corner.x + 0.5 + s.unit(), corner.y + 0.5 + s.unit()};
    Point q{corner.x + 2.5 + s.unit(), corner.y + 2.5 + s.unit()};
    b.segment(b.point(p), b.point(q));
    Point normal{-(q.y - p.y) / 8, (q.x - p.x) / 8};
    auto touching = std::min<std::size_t>(std::size_t(s.between(1, 4)), (n - b.size()) / 2);
    for (std::size_t k = 0; k < touching; ++k) {
      double t = 0.15 + 0.2 * double(k) + 0.1 * s.unit();  // distinct t: the touching ones stay apart
      Point end{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
      int far_side = s.coin() ? 1 : -1, end_side = s.coin() ? 1 : -1;
      Point far{end.x + far_side * normal.x, end.y + far_side * normal.y};
      // Moving y up moves the point to the left of pq when pq heads right (x grows): q.x > p.x.
      int up = end_side;
      for (int guard = 0; orient(p, q, end) != end_side && guard < 64; ++guard)
        end.y = nudged(end.y, up);
      end.y = nudged(end.y, up * int(s.below(3)));
      b.segment(b.point(far), b.point(end));
    }
  }
  while (b.size() < n) b.point({double(s.between(0, 5 * int64_t(m))), -1});
  return shuffled(std::move(b.in), s);
}

// Per cell a bundle of 2 … 5 long segments whose ends are a few ulps apart at either end: nearly
// parallel, some crossing at a shallow angle (ends in one order at the left, another at the
// right), some not, some sharing an end.
Input nearly_parallel(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  std::size_t m = cells_for(std::max<std::size_t>(1, n / 8));
  for (std::size_t c = 0; c < m * m && b.size() + 4 <= n; ++c) {
    Point corner{double(4 * (c / m)), double(4 * (c % m))};
    Point p{corner.x + 0.25 + 0.5 * s.unit(), corner.y + 0.5 + 2 * s.unit()};
    Point q{corner.x + 3.25 + 0.5 * s.unit(), corner.y + 0.5 + 2 * s.unit()};
    auto count = std::min<std::size_t>(std::size_t(s.between(2, 5)), (n - b.size()) / 2);
    for (std::size_t k = 0; k < count; ++k) {
      Point from{p.x, nudged(p.y, int(s.between(-6, 6)))}, to{q.x, nudged(q.y, int(s.between(-6, 6)))};
      b.segment(b.point(from), b.point(to));
    }
  }
  while (b.size() < n) b.point({double(s.between(0, 4 * int64_t(m))), -1});
  return shuffled(std::move(b.in), s);
}

// The integer lattice, row by row, with axis-parallel segments along its lines: they overlap,
// contain one another and cross only at lattice points, which are all input vertices.
Input grid_segments(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  std::size_t k = std::max<std::size_t>(2, cells_for(n));
  for (std::size_t i = 0; i < n; ++i) b.point({double(i % k), double(i / k)});
  auto exists = [&](std::size_t x, std::size_t y) { return y * k + x < n; };
  for (std::size_t tries = 0; tries < n / 2 + 8 && n >= 2; ++tries) {
    auto along = std::size_t(s.between(1, int64_t(k / 2 + 1)));
    auto x = std::size_t(s.below(k)), y = std::size_t(s.below(k));
    if (s.coin()) {  // horizontal: the right end exists, so every point left of it does
      if (x + along >= k || !exists(x + along, y)) continue;
      b.segment(uint32_t(y * k + x), uint32_t(y * k + x + along));
    } else {  // vertical: the top end exists, so every point below it does
      if (!exists(x, y + along)) continue;
      b.segment(uint32_t(y * k + x), uint32_t((y + along) * k + x));
    }
  }
  return shuffled(std::move(b.in), s);
}

// A simple polygon of n vertices: star-shaped about the origin, vertex i at angle 2πi/n and a
// random radius in [1/2, 1). Rounding moves a vertex's angle by about 1e-16, far less than the
// 2π/n between neighbours, so the loop stays simple; the test checks it exactly.
Input star_polygon(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  for (std::size_t i = 0; i < n; ++i) {
    double angle = 2 * M_PI * double(i) / double(n), r = 0.5 + 0.5 * s.unit();
    b.point({r * std::cos(angle), r * std::sin(angle)});
  }
  if (n >= 3)
    for (uint32_t i = 0; i < n; ++i) b.segment(i, uint32_t((i + 1) % n));
  return shuffled(std::move(b.in), s);
}

// --- Inputs that refinement finds hard: small input angles, slivers, tiny features ---------
// Each is a closed domain (loops of segments around it), so that the default carving, which
// removes what is reachable from outside, leaves something to refine. Directions are rounded
// (cos, sin), so the angles they promise hold to within rounding (about 1e-14 degrees); the
// promises that need exactness (no contacts, points on one line) use exact coordinates.

constexpr double kDegree = M_PI / 180;

// Closed fans in cells of side 64: per cell an apex at the cell's centre and 2 … 6 arms of one
// length L in [16, 28), each arm's direction the previous one's turned by an angle drawn from
// [1°, 50°] (at most 250° in all), the arm ends joined by a rim. A fan is a polygon cut into
// isosceles triangles with apex angles of 1° … 50°; the rim meets the arms at base angles of
// at least 65°, so the only angles below 60° between segments are at the apexes. n: the points,
// about n/4 fans (k + 1 points for k arms); the 1 or 2 points left over, and all of them below
// n = 3, sit near a cell corner, outside every fan (at least 41 from a centre).
Input sharp_fans(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  const std::size_t m = cells_for(std::max<std::size_t>(1, n / 3));
  std::size_t c = 0;
  for (; n - b.size() >= 3; ++c) {  // at most n/3 fans: the m·m cells suffice
    const auto arms = std::min<std::size_t>(std::size_t(s.between(2, 6)), n - b.size() - 1);
    const Point apex{double(64 * (c / m) + 32), double(64 * (c % m) + 32)};
    const double length = 16 + 12 * s.unit();
    double angle = 2 * M_PI * s.unit();
    const uint32_t a = b.point(apex);
    for (std::size_t k = 0; k < arms; ++k) {
      if (k > 0) angle += (1 + 49 * s.unit()) * kDegree;
      const uint32_t end =
          b.point({apex.x + length * std::cos(angle), apex.y + length * std::sin(angle)});
      b.segment(a, end);
      if (k > 0) b.segment(end - 1, end);  // the rim, from the previous arm's end
    }
  }
  const std::size_t corner = c % (m * m);
  for (double k = 0; b.size() < n; ++k)
    b.point({double(64 * (corner / m) + 2), double(64 * (corner % m) + 2) + k});
  return shuffled(std::move(b.in), s);
}

// A polygon of n vertices with 1 … 3 sharp spikes (at most n/3): vertex i at angle
// θ0 + 2πi/n, on the unit circle except the spike tips, which lie further out on their own
// ray, where the angle between the edges to their two neighbours (both on the circle) is drawn
// from [1°, 20°]. Tips are at least 3 apart along the loop, so no vertex neighbours two. The
// polygon is star-shaped about the origin (angles strictly increasing, every gap below π), so
// it is simple; every angle other than a tip's is at least 60° (a regular polygon's, or beside
// a tip, more). Below n = 3: points on the unit circle, no segments.
Input spiky_polygon(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  const double start = 2 * M_PI * s.unit(), step = 2 * M_PI / double(std::max<std::size_t>(n, 1));
  std::vector<bool> tip(n, false);
  std::vector<std::size_t> tips;
  const std::size_t want = std::min<std::size_t>(std::size_t(1 + s.below(3)), n / 3);
  for (int tries = 0; tips.size() < want && tries < 64; ++tries) {
    const auto i = std::size_t(s.below(n));
    bool apart = true;
    for (std::size_t j : tips) {
      const std::size_t d = i > j ? i - j : j - i;
      apart = apart && std::min(d, n - d) >= 3;
    }
    if (apart) tips.push_back(i), tip[i] = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = start + double(i) * step;
    double r = 1;
    // Neighbours at angles ±step on the unit circle; a tip at radius r sees them under
    // α = 2·atan(sin(step) / (r − cos(step))).
    if (tip[i]) r = std::cos(step) + std::sin(step) / std::tan((1 + 19 * s.unit()) * kDegree / 2);
    b.point({r * std::cos(angle), r * std::sin(angle)});
  }
  if (n >= 3)
    for (uint32_t i = 0; i < n; ++i) b.segment(i, uint32_t((i + 1) % n));
  return shuffled(std::move(b.in), s);
}

// A long thin rectangle [0, A] × [0, 1] or triangle (0, 0), (A, 0), (tA, 1) with t in
// [1/4, 3/4], A drawn from [8, 1000) (log-uniform), maybe turned upright (x and y swapped). The
// n points all lie on its boundary, which is one loop of segments: the corners, then extra
// vertices spread along the long sides (only along the base, y = 0, for the triangle), exactly
// on them, since those sides are axis-parallel. n = 3 is a triangle; below, the first corners
// and no segments.
Input thin_sliver(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  const double length = 8 * std::pow(125.0, s.unit());
  const bool triangle = n == 3 || s.coin(), upright = s.coin();
  // `count` abscissas strictly inside (0, length), increasing.
  auto along = [&](std::size_t count) {
    std::vector<double> xs(count);
    for (std::size_t j = 0; j < count; ++j)
      xs[j] = length * (double(j) + 0.25 + 0.5 * s.unit()) / double(count);
    return xs;
  };
  std::vector<Point> loop;
  if (n >= 3) {
    const std::size_t extra = n - (triangle ? 3 : 4);
    const std::size_t bottom = triangle ? extra : std::size_t(s.below(extra + 1));
    loop.push_back({0, 0});
    for (double x : along(bottom)) loop.push_back({x, 0});
    loop.push_back({length, 0});
    if (triangle) {
      loop.push_back({length * (0.25 + 0.5 * s.unit()), 1});
    } else {
      loop.push_back({length, 1});
      std::vector<double> top = along(extra - bottom);
      for (auto x = top.rbegin(); x != top.rend(); ++x) loop.push_back({*x, 1});
      loop.push_back({0, 1});
    }
  } else {
    const std::vector<Point> corners = {{0, 0}, {length, 0}};
    loop.assign(corners.begin(), corners.begin() + std::ptrdiff_t(n));
  }
  for (const Point& p : loop) b.point(upright ? Point{p.y, p.x} : p);
  if (n >= 3)
    for (uint32_t i = 0; i < n; ++i) b.segment(i, uint32_t((i + 1) % n));
  return shuffled(std::move(b.in), s);
}

// The unit square (a loop of its four sides) with a cluster of short segments of length 1e-4
// near one of its corners: segment i in cell i of a k × k block of cells of side 4e-4 that
// starts 1e-3 from the corner, at a random direction, its midpoint within 1e-4 of the cell's
// centre, so that no two meet (they stay 5e-5 inside their cells). Features four orders of
// magnitude apart. n: 4 corners and (n − 4)/2 short segments, one more point alone in the next
// cell when n is odd; below n = 4 no square, only the cluster.
Input tiny_features(std::size_t n, uint64_t seed) {
  Stream s(seed);
  Builder b;
  const bool flip_x = s.coin(), flip_y = s.coin();  // which corner
  auto at_corner = [&](const Point& p) {
    return Point{flip_x ? 1 - p.x : p.x, flip_y ? 1 - p.y : p.y};
  };
  if (n >= 4) {
    for (const Point& p : {Point{0, 0}, Point{1, 0}, Point{1, 1}, Point{0, 1}}) b.point(p);
    for (uint32_t i = 0; i < 4; ++i) b.segment(i, (i + 1) % 4);
  }
  const std::size_t count = (n - b.size()) / 2;
  const std::size_t k = cells_for(count + 1);
  constexpr double kCell = 4e-4, kOffset = 1e-3, kHalf = 5e-5;
  auto centre = [&](std::size_t i) {
    return Point{kOffset + kCell * (double(i / k) + 0.5) + 2e-4 * (s.unit() - 0.5),
                 kOffset + kCell * (double(i % k) + 0.5) + 2e-4 * (s.unit() - 0.5)};
  };
  for (std::size_t i = 0; i < count; ++i) {
    const Point c = centre(i);
    const double angle = 2 * M_PI * s.unit(), dx = kHalf * std::cos(angle), dy = kHalf * std::sin(angle);
    const uint32_t a = b.point(at_corner({c.x - dx, c.y - dy}));
    b.segment(a, b.point(at_corner({c.x + dx, c.y + dy})));
  }
  if (b.size() < n) b.point(at_corner(centre(count)));
  return shuffled(std::move(b.in), s);
}

}  // namespace

std::vector<Family> pslg_families() {
  return {
      {"pslg-random-segments", "random matching of uniform points, crossing pairs dropped (exact)",
       random_segments, true},
      {"pslg-points-segments", "uniform points with n/10 non-crossing segments between neighbours",
       points_segments, true},
      {"pslg-polygon-holes", "square with polygonal holes, a seed at each hole's centre",
       polygon_holes, true},
      {"pslg-through-vertices", "lattice segments with input points exactly on them",
       through_vertices, true},
      {"pslg-collinear-overlap", "overlapping collinear lattice segments, some repeated or empty",
       collinear_overlap, true},
      {"pslg-crossing-stars", "stars of crossing segments, concurrent (exact) or rounded",
       crossing_stars, true},
      {"pslg-near-crossing", "segments ending a few ulps from another, on either side",
       near_crossing, true},
      {"pslg-nearly-parallel", "bundles of segments a few ulps apart, some crossing shallowly",
       nearly_parallel, true},
      {"pslg-grid-segments", "axis-parallel segments along the integer lattice, overlapping",
       grid_segments, true},
      {"pslg-crack", "square with slits from the boundary and cracks inside", crack, true},
      {"pslg-star-polygon", "simple star-shaped polygon of n vertices with random radii",
       star_polygon, true},
      {"pslg-sharp-fans", "closed fans of arms 1-50 degrees apart: small input angles at the apex",
       sharp_fans, true},
      {"pslg-spiky-polygon", "polygon on the unit circle with 1-3 spikes of 1-20 degrees",
       spiky_polygon, true},
      {"pslg-thin-sliver", "thin rectangle or triangle of aspect 8-1000, vertices on its sides",
       thin_sliver, true},
      {"pslg-tiny-features", "unit square with a cluster of 1e-4 segments near one corner",
       tiny_features, true},
  };
}

}  // namespace circumspect::fuzz::detail
