// min-angle / max-area: quality bounds, decided exactly.
//
// min-angle: every angle of every triangle is >= the bound (oracle/angle_bound.h: exact tangent
// comparison against a certified enclosure of tan θ). A floating-point filter decides first
// when the computed angle is far from the bound: fl(b − a) has relative error <= 2^-53 per
// component (one rounding of an exact difference), so the computed direction is within
// ~2^-53 rad of the true one; cross, dot and atan2 add a few more ulps. The total is below
// 2^-48 rad; the filter only answers outside a 1e-12 rad band around θ, and only when no
// intermediate can underflow or overflow. Everything else goes to the exact comparison.
// max-area: 2·area (the exact orient2d determinant) <= 2·A, with Shewchuk's orient2d error
// bound as the filter and oracle::compare_twice_area behind it.

#include <cmath>
#include <cstdio>
#include <numbers>

#include "oracle/angle_bound.h"
#include "oracle/exact_extra.h"
#include "properties/checkers.h"

namespace circumspect::properties::detail {
namespace {

constexpr double kEps = 0x1p-53;

// True when every nonzero component is in a range where products neither underflow nor
// overflow, so the relative-error argument of the filter holds.
bool tame(double x) { return x == 0 || (std::abs(x) > 1e-140 && std::abs(x) < 1e140); }

enum class Filter { above, below, unsure };

Filter angle_filter(const Point& a, const Point& b, const Point& c, double bound_rad) {
  double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
  if (!(tame(ux) && tame(uy) && tame(vx) && tame(vy))) return Filter::unsure;
  if ((ux == 0 && uy == 0) || (vx == 0 && vy == 0)) return Filter::unsure;
  double phi = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  if (phi > bound_rad + 1e-12) return Filter::above;
  if (phi < bound_rad - 1e-12) return Filter::below;
  return Filter::unsure;
}

std::string degrees_text(double deg) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", deg);
  return buf;
}

}  // namespace

void check_min_angle(Context& ctx, Violations& out) {
  const double bound = ctx.expect.min_angle_deg;
  const oracle::AngleBound exact(bound);
  const double bound_rad = bound * std::numbers::pi / 180;
  const auto& tris = ctx.ltriangles();
  for (uint32_t t = 0; t < tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      uint32_t apex = tris[t][k];
      const Point &a = ctx.lp(apex), &b = ctx.lp(tris[t][(k + 1) % 3]),
                  &c = ctx.lp(tris[t][(k + 2) % 3]);
      Filter f = angle_filter(a, b, c, bound_rad);
      if (f == Filter::above) continue;
      auto order = f == Filter::below ? oracle::AngleBound::Order::below : exact.compare(a, b, c);
      if (order == oracle::AngleBound::Order::above || order == oracle::AngleBound::Order::equal)
        continue;
      double approx = std::atan2(std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)),
                                 (b.x - a.x) * (c.x - a.x) + (b.y - a.y) * (c.y - a.y)) *
                      180 / std::numbers::pi;
      std::string what = order == oracle::AngleBound::Order::undecided
                             ? " is within 2^-300 (in tangent) of the bound, undecided: "
                             : " is below the bound: ";
      out.add("min-angle", {ctx.tid(t)}, {ctx.vid(apex)},
              "the angle of " + ctx.tname(t) + " at vertex " + ctx.vname(apex) + what + "about " +
                  degrees_text(approx) + " < " + degrees_text(bound) + " degrees");
      break;  // one violation per triangle
    }
  }
}

void check_max_area(Context& ctx, Violations& out) {
  const double A = ctx.expect.max_area, twice = 2 * A;
  const double err_coeff = (3 + 16 * kEps) * kEps;  // Shewchuk's ccwerrboundA
  const auto& tris = ctx.ltriangles();
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Point &a = ctx.lp(tris[t][0]), &b = ctx.lp(tris[t][1]), &c = ctx.lp(tris[t][2]);
    double left = (a.x - c.x) * (b.y - c.y), right = (a.y - c.y) * (b.x - c.x);
    double det = left - right, err = err_coeff * (std::abs(left) + std::abs(right));
    double mag = std::abs(left) + std::abs(right);
    bool filter_ok = std::isfinite(twice) && mag < 1e300 && (mag == 0 || mag > 1e-280);
    int cmp;
    if (filter_ok && det + err < twice)
      cmp = -1;
    else if (filter_ok && det - err > twice)
      cmp = 1;
    else
      cmp = oracle::compare_twice_area(a, b, c, A);
    if (cmp <= 0) continue;
    out.add("max-area", {ctx.tid(t)}, ctx.vids({tris[t][0], tris[t][1], tris[t][2]}),
            ctx.tname(t) + " has area about " + degrees_text(det / 2) + ", above the bound " +
                degrees_text(A));
  }
}

}  // namespace circumspect::properties::detail
