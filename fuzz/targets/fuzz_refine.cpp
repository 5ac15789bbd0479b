// fuzz_refine: any bytes → a PSLG of at most 24 points and 16 segments (decode_pslg) and the
// refinement's bounds → `refine` (impl::refine, called directly for its RefineStats) with the
// Robust kernel and a budget of 20000 Steiner points → the exact `quality` checkers. A throw is a
// finding; so is any violation of the rest of `quality` (valid, vertices, euler, constraints,
// domain, constrained-delaunay), always, since a refinement stopped at its budget must still
// leave a CDT of its vertices. The bounds (min-angle, max-area, with the checker's excuses) are
// checked when refinement ran to its end; a triangle left outside them is a finding unless refine
// may give up there and said it did: the bound is above 20 degrees (Ruppert's proof covers about
// 20.7), the domain has a corner below 60 degrees, a crossing or a T-junction (where the proof
// does not hold), or the finest input feature is below 2^-40 of the coordinates (the checks'
// tolerance),
// and refine counted a point it could not place or a subsegment it could not split (too short,
// or encroached by a vertex at the scale of rounding).
//
// No mesh vertex outside the domain: `quality` allows Steiner points anywhere but requires each
// to be used by a triangle (properties/vertices.cpp), and `domain` requires every triangle to be
// inside the domain, so together they put every Steiner point in the closed domain.
//
// A unit is either
//   - binary: byte 0 chooses the bounds (below), the rest is decode_pslg's layout; or
//   - text ('#' first): a .poly, whose first line may be the comment
//       # refine min-angle DEG max-area A [convex-hull]
//     (absent, or out of refine's range: 20 degrees, no area bound, carved), so that findings and
//     seeds stay readable.
// The bounds byte b: min-angle {0, 20, 25, 30, 33}[b % 5]; max-area 0 (none) for (b / 5) % 5 = 0,
// else E²·2^-(2c+1) for c = (b / 5) % 5, E the larger side of the points' bounding box (so the
// bound means the same at every scale: 1/8 … 1/512 of the box's square); convex-hull when
// (b / 25) % 2 = 1. The domain matters: carved (Triangle without -c), decoded PSLGs rarely close
// a loop, and then nothing is left to refine.
//
// With libFuzzer, a custom mutator keeps byte 0 and hands the rest to the PSLG mutator
// (fuzz/pslg_mutator.h), changing byte 0 now and then instead; a text unit is first encoded as
// binary with the nearest bounds byte.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <numbers>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/io.h"
#include "fuzz/decode.h"
#include "fuzz/targets/target_support.h"
#include "impl/cdt/refine.h"
#include "oracle/exact.h"
#include "properties/check.h"

#ifdef CIRCUMSPECT_FUZZ_REFINE_MUTATOR
#include <random>

#include "fuzz/pslg_mutator.h"
#endif

namespace {

using namespace circumspect;

constexpr std::size_t kMaxPoints = 24, kMaxSegments = 16;
constexpr std::size_t kMaxSteiner = 20000;
constexpr std::array<double, 5> kMinAngles = {0, 20, 25, 30, 33};
constexpr int kAreaChoices = 5;  // none, then E²/8, E²/32, E²/128, E²/512

struct Bounds {
  double min_angle_deg = 20;
  double max_area = 0;
  bool keep_convex_hull = false;
};

struct Unit {
  Input input;
  Bounds bounds;
};

// The larger side of the points' bounding box (0 without points).
double extent(const Input& input) {
  if (input.points.empty()) return 0;
  double x0 = input.points[0].x, x1 = x0, y0 = input.points[0].y, y1 = y0;
  for (const Point& p : input.points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  return std::max(x1 - x0, y1 - y0);
}

// E²·2^-(2c+1), or 0 (no bound) for c = 0 and wherever it is not a positive finite double.
double area_bound(const Input& input, int choice) {
  if (choice == 0) return 0;
  const double e = extent(input), area = std::ldexp(e * e, -(2 * choice + 1));
  return std::isfinite(area) && area > 0 ? area : 0;
}

Bounds bounds_of_byte(uint8_t b, const Input& input) {
  return {kMinAngles[b % 5], area_bound(input, b / 5 % kAreaChoices), b / 25 % 2 == 1};
}

// The directive comment of a text unit, when its first line is one; fields it does not name
// keep their defaults.
Bounds bounds_of_text(std::string_view text) {
  Bounds bounds;
  const std::string_view line = text.substr(0, text.find('\n'));
  constexpr std::string_view kDirective = "# refine";
  if (line.substr(0, kDirective.size()) != kDirective) return bounds;
  std::string_view rest = line.substr(kDirective.size());
  auto word = [&]() {
    const std::size_t from = rest.find_first_not_of(" \t\r");
    if (from == std::string_view::npos) return std::string_view{};
    rest.remove_prefix(from);
    const std::size_t len = std::min(rest.find_first_of(" \t\r"), rest.size());
    const std::string_view w = rest.substr(0, len);
    rest.remove_prefix(len);
    return w;
  };
  auto number = [&](double fallback) {
    const std::string_view w = word();
    double v = fallback;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    return ec == std::errc{} && end == w.data() + w.size() && std::isfinite(v) ? v : fallback;
  };
  for (std::string_view w = word(); !w.empty(); w = word()) {
    if (w == "min-angle") bounds.min_angle_deg = number(bounds.min_angle_deg);
    else if (w == "max-area") bounds.max_area = number(bounds.max_area);
    else if (w == "convex-hull") bounds.keep_convex_hull = true;
  }
  // Out of refine's range (an InputError, not a finding): the defaults instead.
  if (!(bounds.min_angle_deg >= 0 && bounds.min_angle_deg < 60)) bounds.min_angle_deg = 20;
  if (!(bounds.max_area >= 0)) bounds.max_area = 0;
  return bounds;
}

Unit decode_unit(const uint8_t* data, std::size_t size) {
  Unit unit;
  if (size > 0 && data[0] == '#') {
    unit.input = fuzz::decode_pslg(data, size, kMaxPoints, kMaxSegments);
    unit.bounds = bounds_of_text({reinterpret_cast<const char*>(data), size});
    return unit;
  }
  const uint8_t b = size > 0 ? data[0] : 0;
  unit.input = fuzz::decode_pslg(size > 0 ? data + 1 : data, size > 0 ? size - 1 : 0, kMaxPoints,
                                 kMaxSegments);
  unit.bounds = bounds_of_byte(b, unit.input);
  return unit;
}

// The sides of the domain: the input segments and, where the hull bounds the domain
// (--convex-hull, or no segments), the hull edges through every point on the hull (exact).
std::vector<std::array<Point, 2>> domain_sides(const Input& input, bool keep_convex_hull) {
  const auto& pts = input.points;
  std::vector<std::array<Point, 2>> sides;
  for (const Segment& s : input.segments)
    if (!(pts[s[0]] == pts[s[1]])) sides.push_back({pts[s[0]], pts[s[1]]});
  if (keep_convex_hull || input.segments.empty()) {
    std::vector<Point> p = pts;
    std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) {
      return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() >= 3) {
      std::vector<Point> hull;  // Andrew's monotone chain, keeping collinear points
      for (int pass = 0; pass < 2; ++pass) {
        const std::size_t base = hull.size();
        for (const Point& q : p) {
          while (hull.size() >= base + 2 &&
                 oracle::orient2d(hull[hull.size() - 2], hull.back(), q) < 0)
            hull.pop_back();
          hull.push_back(q);
        }
        hull.pop_back();
        std::reverse(p.begin(), p.end());
      }
      for (std::size_t i = 0; i < hull.size(); ++i)
        if (!(hull[i] == hull[(i + 1) % hull.size()])) sides.push_back({hull[i], hull[(i + 1) % hull.size()]});
    }
  }
  return sides;
}

// Max |coordinate| over the smallest nonzero feature (a distance between two points, or from a
// point to a side of the domain whose line it is not on: a segment, or a hull edge where the
// hull bounds the domain; a point 5e-319 inside the hull edge x = 0 was taken for a resolved
// input before, and the bounds that refine gave up on there for a guarantee): 0 when there is nothing to grade (one location,
// or every point at the origin), infinity when a feature underflows to 0. Refinement grades its
// points down to the local feature size, and rounded split points carry errors relative to the
// coordinates' magnitude, so this ratio says how many ulps the finest feature spans. Distances
// are computed in doubles: an approximation is enough for the thresholds below.
double scale_ratio(const Input& input, bool keep_convex_hull) {
  const auto& pts = input.points;
  double largest = 0, feature = INFINITY;
  for (const Point& p : pts) largest = std::max({largest, std::fabs(p.x), std::fabs(p.y)});
  if (largest == 0) return 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j)
      if (!(pts[i] == pts[j])) feature = std::min(feature, std::hypot(pts[i].x - pts[j].x, pts[i].y - pts[j].y));
  for (const auto& [a, b] : domain_sides(input, keep_convex_hull)) {
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (!(length > 0) || !std::isfinite(length)) continue;
    for (const Point& p : pts) {
      if (oracle::orient2d(a, b, p) == 0) continue;
      const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      feature = std::min(feature, std::fabs(cross) / length);
    }
  }
  if (feature == INFINITY) return 0;
  return feature > 0 ? largest / feature : INFINITY;
}

// Past 2^60 ulps cannot resolve the features, and the budget is spent long before the bounds
// are met: such units are skipped, not reported.
constexpr double kMeaningfulScale = 0x1p60;
// Within 2^40 every feature is wider than the checks' tolerance T = 2^-40·M: the scale at which
// refine's guarantee is claimed (README).
constexpr double kResolvedScale = 0x1p40;
// Ruppert's proof covers about 20.7 degrees; the fuzzer's bounds are 0, 20, 25, 30, 33.
constexpr double kProvenBound = 20;

// Whether the domain has a corner where Ruppert's proof does not hold: two sides meeting below
// 60 degrees (floating point, with a margin toward "small"), sides that overlap, cross or touch
// anywhere but at a common end (every crossing and T-junction counts: conservative), or an input
// point inside a side (domain_sides).
bool small_input_angle(const Input& input, bool keep_convex_hull) {
  const auto& pts = input.points;
  const std::vector<std::array<Point, 2>> sides = domain_sides(input, keep_convex_hull);
  auto on_open = [](const Point& a, const Point& b, const Point& p) {
    return !(p == a) && !(p == b) && oracle::orient2d(a, b, p) == 0 &&
           std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
           std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
  };
  for (const auto& [a, b] : sides)
    for (const Point& p : pts)
      if (on_open(a, b, p)) return true;
  for (std::size_t i = 0; i < sides.size(); ++i)
    for (std::size_t j = i + 1; j < sides.size(); ++j) {
      const auto &[a, b] = sides[i];
      const auto &[c, d] = sides[j];
      const Point* common = nullptr;
      const Point *x = nullptr, *y = nullptr;
      if (a == c) common = &a, x = &b, y = &d;
      else if (a == d) common = &a, x = &b, y = &c;
      else if (b == c) common = &b, x = &a, y = &d;
      else if (b == d) common = &b, x = &a, y = &c;
      if (common) {
        if (*x == *y) continue;  // the same side twice
        const double ux = x->x - common->x, uy = x->y - common->y;
        const double wx = y->x - common->x, wy = y->y - common->y;
        const double angle = std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy);
        if (!(angle >= std::numbers::pi / 3 + 1e-6)) return true;
        continue;
      }
      const double o1 = oracle::orient2d(a, b, c), o2 = oracle::orient2d(a, b, d);
      const double o3 = oracle::orient2d(c, d, a), o4 = oracle::orient2d(c, d, b);
      if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return true;  // a proper crossing (touching was found as a point inside a side)
    }
  return false;
}

std::string format_bounds(const Bounds& b) {
  return "# refine min-angle " + format_double(b.min_angle_deg) + " max-area " +
         format_double(b.max_area) + (b.keep_convex_hull ? " convex-hull" : "");
}

std::string describe_stats(const impl::RefineStats& s) {
  return "stats: circumcentres " + std::to_string(s.circumcentres) + ", off-centres " +
         std::to_string(s.offcentres) + ", splits " + std::to_string(s.splits) + ", corners " +
         std::to_string(s.corners) + ", rungs " + std::to_string(s.rungs) + ", flat " +
         std::to_string(s.flat) + ", unplaceable " +
         std::to_string(s.unplaceable) + ", unsplittable " + std::to_string(s.unsplittable) +
         ", ulp apexes " + std::to_string(s.ulp_apexes) + ", bent " + std::to_string(s.bent) +
         ", split inward " + std::to_string(s.inward) +
         (s.stopped ? ", stopped at the budget" : "");
}

// As report_pslg_finding, but the .poly carries the bounds in its directive line, so the text
// from that line on is a unit that replays the finding.
[[noreturn]] void report(const std::string& what, const Unit& unit) {
  std::fprintf(stderr, "FINDING: %s\n# as a fuzz_refine unit (.poly):\n%s\n%s", what.c_str(),
               format_bounds(unit.bounds).c_str(), poly_text(unit.input).c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Unit unit = decode_unit(data, size);
  const double ratio = scale_ratio(unit.input, unit.bounds.keep_convex_hull);
  if (!(ratio <= kMeaningfulScale)) return 0;
  Options options;
  options.kernel = Kernel::robust;
  options.min_angle_deg = unit.bounds.min_angle_deg;
  options.max_area = unit.bounds.max_area;
  options.keep_convex_hull = unit.bounds.keep_convex_hull;
  options.max_steiner = kMaxSteiner;
  impl::RefineStats stats;
  Mesh mesh;
  try {
    mesh = impl::refine(unit.input, options, &stats);
  } catch (const std::exception& e) {
    report(std::string("refine (robust) threw: ") + e.what(), unit);
  }
  properties::Expect expect;
  expect.kind = properties::Expectation::quality;
  expect.keep_convex_hull = unit.bounds.keep_convex_hull;
  if (!stats.stopped) {  // stopped: a CDT of its vertices, no promise about the bounds
    expect.min_angle_deg = unit.bounds.min_angle_deg;
    expect.max_area = unit.bounds.max_area;
  }
  properties::Report result;
  try {
    result = properties::check(unit.input, mesh, expect);
  } catch (const std::exception& e) {
    report(std::string("the quality check of refine's mesh threw: ") + e.what(), unit);
  }
  if (result.ok()) return 0;
  // A bound missed where refine may give up (README, "What is guaranteed"): above the proven
  // bound or below the resolved scale, with the give-up reported (a point it could not place,
  // a subsegment it could not split). A silent miss, a miss where the proof holds, and every
  // other property are findings.
  const bool guaranteed = unit.bounds.min_angle_deg <= kProvenBound && ratio <= kResolvedScale &&
                          !small_input_angle(unit.input, unit.bounds.keep_convex_hull);
  const bool gave_up = stats.unplaceable + stats.unsplittable + stats.ulp_apexes + stats.flat > 0;
  const bool only_bounds = std::all_of(result.violations.begin(), result.violations.end(),
                                       [](const properties::Violation& v) {
                                         return v.property == "min-angle" || v.property == "max-area";
                                       });
  if (only_bounds && gave_up && !guaranteed) return 0;
  report("refine (robust) fails the quality check" +
             std::string(stats.stopped ? " (stopped at the budget: bounds not checked)" : "") +
             (only_bounds ? std::string(guaranteed ? " where the bounds are guaranteed"
                                                   : " without reporting a give-up")
                          : std::string()) +
             ": " + fuzz::describe_violations(result.violations) + "; " + describe_stats(stats),
         unit);
  return 0;
}

#ifdef CIRCUMSPECT_FUZZ_REFINE_MUTATOR
extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace {

// The bounds byte nearest a text unit's bounds (area by its exponent relative to E²).
uint8_t byte_of_bounds(const Bounds& bounds, const Input& input) {
  int angle = 0;
  for (int k = 0; k < 5; ++k)
    if (std::fabs(kMinAngles[k] - bounds.min_angle_deg) <
        std::fabs(kMinAngles[angle] - bounds.min_angle_deg))
      angle = k;
  int area = 0;
  const double e = extent(input);
  if (bounds.max_area > 0 && e > 0) {
    const double c = (std::log2(e * e / bounds.max_area) - 1) / 2;
    area = std::isfinite(c) ? std::clamp(int(std::lround(c)), 1, kAreaChoices - 1) : 1;
  }
  const int b = angle + 5 * area + 25 * (bounds.keep_convex_hull ? 1 : 0);
  return uint8_t(b == '#' ? b + 50 : b);  // b + 50 names the same bounds and is not text
}

}  // namespace

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size,
                                          unsigned int seed) {
  if (max_size < 2) return LLVMFuzzerMutate(data, size, max_size);
  if (size == 0 || data[0] == '#') {
    const Unit unit = decode_unit(data, size);
    const std::vector<uint8_t> body = fuzz::encode_pslg(unit.input);
    if (body.size() + 1 > max_size) return LLVMFuzzerMutate(data, size, max_size);
    data[0] = byte_of_bounds(unit.bounds, unit.input);
    std::copy(body.begin(), body.end(), data + 1);
    size = body.size() + 1;
  }
  std::minstd_rand pick(seed);
  if (pick() % 8 == 0) {
    uint8_t b = uint8_t(pick());
    data[0] = b == '#' ? uint8_t(b + 50) : b;
    return size;
  }
  return 1 + fuzz::mutate_pslg_bytes(data + 1, size - 1, max_size - 1, seed, kMaxPoints,
                                     kMaxSegments, &LLVMFuzzerMutate);
}
#endif
